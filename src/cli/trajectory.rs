//! `eompc trajectory`: build a reference trajectory, print its summary, optionally write the
//! sampled reference (CSV) and its top-view and 3-D figures (PNG and SVG).

use super::CliError;
use report::{save, TopView, TrajectoryDrawing, View3d};
use std::path::{Path, PathBuf};
use trajectory::presets::Landmark;
use trajectory::{preset, Site, Summary, TimeLaw, Trajectory, TrajectoryOptions, WaypointSet};

/// Arguments of `eompc trajectory`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Named preset [default: blue-endeavour, our reconstruction of the paper's path].
    #[arg(long, value_name = "NAME", conflicts_with = "waypoints")]
    preset: Option<String>,
    /// Waypoint file instead of a preset: UUV Simulator's YAML (.yaml/.yml) or the same in TOML.
    #[arg(long, value_name = "FILE")]
    waypoints: Option<PathBuf>,
    /// Print the summary as exactly one JSON object.
    #[arg(long)]
    json: bool,
    /// Also write trajectory.csv and the figures (PNG and SVG) into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// LIPB blend radius R in m [default: the preset's, else 10 as in UUV Simulator].
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    radius: Option<f64>,
    /// Time law [default: the preset's (arc-length), else lipb].
    #[arg(long, value_name = "LAW", value_parser = ["lipb", "arc-length"])]
    time_law: Option<String>,
    /// Site file with the net pen to draw [default: the embedded Blue Endeavour site].
    #[arg(long, value_name = "FILE")]
    site: Option<PathBuf>,
    /// Rows per second of trajectory.csv.
    #[arg(
        long,
        value_name = "HZ",
        default_value_t = 10.0,
        allow_negative_numbers = true
    )]
    rate: f64,
}

/// What the trajectory is built from, for messages and figure labels.
struct Source {
    name: String,
    title: String,
    description: String,
    waypoints: WaypointSet,
    options: TrajectoryOptions,
    landmarks: Vec<Landmark>,
    reconstruction: bool,
}

fn source(args: &Args) -> Result<Source, CliError> {
    if let Some(path) = &args.waypoints {
        let waypoints = WaypointSet::from_path(path).map_err(|e| CliError(e.to_string()))?;
        return Ok(Source {
            name: path.display().to_string(),
            title: path.display().to_string(),
            description: format!("waypoint file {}", path.display()),
            waypoints,
            options: TrajectoryOptions::default(),
            landmarks: vec![],
            reconstruction: false,
        });
    }
    let name = args.preset.as_deref().unwrap_or("blue-endeavour");
    let p = preset(name).map_err(|e| CliError(e.to_string()))?;
    Ok(Source {
        name: p.name.to_string(),
        title: p.title.to_string(),
        description: p.description.to_string(),
        waypoints: p.waypoints().map_err(|e| CliError(e.to_string()))?,
        options: p.options,
        landmarks: (p.landmarks)(),
        reconstruction: true,
    })
}

/// Run `eompc trajectory`.
pub fn run(args: Args) -> Result<(), CliError> {
    // A controller's bounds: --rate 1e300 asked for more rows than a Vec can hold.
    let (lo, hi) = (mpc::config::MIN_RATE_HZ, mpc::config::MAX_RATE_HZ);
    if !(lo..=hi).contains(&args.rate) {
        return Err(CliError(format!(
            "--rate must be in [{lo}, {hi}] Hz, got {}",
            args.rate
        )));
    }
    let source = source(&args)?;
    let mut options = source.options;
    if let Some(radius) = args.radius {
        options.radius = radius;
    }
    if let Some(law) = args.time_law.as_deref().and_then(TimeLaw::from_name) {
        options.time_law = law;
    }
    let traj = Trajectory::new(&source.waypoints, &options)
        .map_err(|e| CliError::context(&source.name, e))?;
    let summary = traj.summary();
    let files = match &args.out {
        Some(dir) => write_outputs(dir, &args, &source, &traj)?,
        None => vec![],
    };
    if args.json {
        println!("{}", json(&source, &options, &summary, &files));
    } else {
        print_text(&source, &options, &summary, &files);
    }
    Ok(())
}

fn write_outputs(
    dir: &Path,
    args: &Args,
    source: &Source,
    traj: &Trajectory,
) -> Result<Vec<PathBuf>, CliError> {
    std::fs::create_dir_all(dir).map_err(|e| CliError::context(dir.display(), e))?;
    let csv = dir.join("trajectory.csv");
    report::reference_csv::write(&csv, &traj.sample(1.0 / args.rate))
        .map_err(|e| CliError(e.to_string()))?;
    let site = match &args.site {
        Some(path) => Site::from_path(path),
        None => Site::blue_endeavour(),
    }
    .map_err(|e| CliError(e.to_string()))?;
    let (note, label) = if source.reconstruction {
        (
            format!("reconstructed trajectory: our reconstruction of the paper's path, not its waypoints ({} waypoints)", traj.waypoints().len()),
            "reconstructed trajectory",
        )
    } else {
        (source.description.clone(), "reference trajectory")
    };
    let drawing = |view: &str| {
        TrajectoryDrawing::new(
            traj,
            &site.net_pen,
            &format!("{}: {view}", source.title),
            &note,
            label,
        )
        .with_landmarks(source.landmarks.clone())
    };
    let top = save(&TopView(drawing("top view")), dir, "top_view")
        .map_err(|e| CliError(e.to_string()))?;
    let view3d =
        save(&View3d(drawing("3-D view")), dir, "view_3d").map_err(|e| CliError(e.to_string()))?;
    Ok(vec![csv, top.png, top.svg, view3d.png, view3d.svg])
}

fn json(
    source: &Source,
    options: &TrajectoryOptions,
    summary: &Summary,
    files: &[PathBuf],
) -> serde_json::Value {
    let mut value = serde_json::json!({
        "trajectory": source.name,
        "description": source.description,
        "reconstruction": source.reconstruction,
        "time_law": options.time_law.name(),
        "blend_radius_m": options.radius,
        "waypoints": summary.waypoints,
        "length_m": summary.length_m,
        "duration_s": summary.duration_s,
        "max_speed_mps": summary.max_speed_mps,
        "start": summary.start,
        "end": summary.end,
    });
    if !files.is_empty() {
        value["files"] = files.iter().map(|f| f.display().to_string()).collect();
    }
    value
}

fn print_text(source: &Source, options: &TrajectoryOptions, summary: &Summary, files: &[PathBuf]) {
    println!("trajectory     {} — {}", source.name, source.description);
    let ramps = match options.time_law {
        TimeLaw::ArcLength => format!(" ({} s ramps)", options.ramp_s),
        TimeLaw::Lipb => String::new(),
    };
    println!(
        "time law       {}{ramps}, blend radius {} m",
        options.time_law.name(),
        options.radius
    );
    println!("waypoints      {}", summary.waypoints);
    println!("length_m       {:.3}", summary.length_m);
    println!("duration_s     {:.3}", summary.duration_s);
    println!("max_speed_mps  {:.4}", summary.max_speed_mps);
    println!("start          {:?}", summary.start);
    println!("end            {:?}", summary.end);
    for file in files {
        println!("wrote          {}", file.display());
    }
}
