//! `eompc analyze`: analyses of the problem itself. `convexity` runs the test of §4.1 on the
//! vehicle's B_T: the eigenvalues of ∇²p of p(f_T, ν) = f_Tᵀ B_Tᵀ ν and the verdict. `trim`
//! plans the inspection at several net buoyancies (ballast) and recommends the ballast.

use super::CliError;
use std::path::PathBuf;

/// Arguments of `eompc analyze`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    analysis: Analysis,
}

#[derive(clap::Subcommand, Debug)]
enum Analysis {
    /// The convexity test of §4.1: eigenvalues of the Hessian of p(f_T, ν) for the vehicle's B_T.
    Convexity(ConvexityArgs),
    /// The plan's energy against the net buoyancy, and the ballast of least energy that keeps
    /// the vehicle buoyant enough to surface on failure.
    Trim(TrimArgs),
    /// The lever table: the plan's energy as the inspection's freedoms are given one at a
    /// time (timing on the path, the corridor, a heading band, a speed cap, trim).
    Levers(LeverArgs),
}

#[derive(clap::Args, Debug)]
struct LeverArgs {
    /// The first step's corridor, "on the path" [m].
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.05,
        allow_negative_numbers = true
    )]
    on_path: f64,
    /// The heading band of the third step [degrees].
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 30.0,
        allow_negative_numbers = true
    )]
    band: f64,
    /// The speed cap of the fourth step [m/s].
    #[arg(
        long,
        value_name = "MPS",
        default_value_t = 0.4,
        allow_negative_numbers = true
    )]
    speed_cap: f64,
    /// The net buoyancy of the fifth step [N].
    #[arg(
        long,
        value_name = "N",
        default_value_t = 20.0,
        allow_negative_numbers = true
    )]
    net: f64,
    /// The current's speed [m/s] (a current makes each plan ≈ 30× slower: its derivatives
    /// take the dual-number path).
    #[arg(
        long,
        value_name = "MPS",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    current: f64,
    #[command(flatten)]
    planner: PlannerArgs,
}

#[derive(clap::Args, Debug)]
struct TrimArgs {
    /// Net buoyancies B − W to plan at [N].
    #[arg(long, value_delimiter = ',', default_values_t = [270.0, 150.0, 100.0, 50.0, 20.0, 0.0], allow_negative_numbers = true)]
    nets: Vec<f64>,
    /// Current speeds to plan in [m/s] (a current makes each plan ≈ 30× slower: its
    /// derivatives take the dual-number path).
    #[arg(long, value_delimiter = ',', default_values_t = [0.0])]
    currents: Vec<f64>,
    /// The least net buoyancy a recommended trim keeps [N].
    #[arg(long, value_name = "N", default_value_t = 20.0)]
    min_net: f64,
    #[command(flatten)]
    planner: PlannerArgs,
}

/// What the analyses that plan share: the planner, the vehicle, the output.
#[derive(clap::Args, Debug)]
struct PlannerArgs {
    /// Direction the currents flow toward [degrees from +x toward +y].
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 90.0,
        allow_negative_numbers = true
    )]
    current_direction: f64,
    /// The planner's configuration (TOML) instead of the embedded `configs/plan.toml`.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Override a planner field (repeatable), as `eompc plan --set`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Vehicle parameter file (TOML) instead of the embedded RexROV 2 preset.
    #[arg(long, value_name = "FILE")]
    vehicle: Option<PathBuf>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
}

impl PlannerArgs {
    /// The planner's configuration and the preset's mission in a current of `speed` m/s
    /// toward `--current-direction`.
    fn mission(&self, speed: f64) -> Result<(plan::PlanConfig, plan::Mission), CliError> {
        let current = [speed, self.current_direction];
        let config = super::plan::plan_config(self.config.as_deref(), &self.set)?;
        let params = super::load::vehicle_params(self.vehicle.as_deref())?;
        let reference = sim::scenario::ReferenceSpec::Preset("blue-endeavour".into());
        let (mission, _) = super::plan::mission(&config, &reference, params, current)?;
        Ok((config, mission))
    }
}

#[derive(clap::Args, Debug)]
struct ConvexityArgs {
    /// Print one JSON object instead of the Markdown paragraph.
    #[arg(long)]
    json: bool,
    /// Vehicle parameter file (TOML) instead of the embedded RexROV 2 preset.
    #[arg(long, value_name = "FILE")]
    vehicle: Option<PathBuf>,
}

/// Run `eompc analyze`.
pub fn run(args: Args) -> Result<(), CliError> {
    match args.analysis {
        Analysis::Convexity(a) => convexity(a),
        Analysis::Trim(a) => trim(a),
        Analysis::Levers(a) => levers(a),
    }
}

fn levers(args: LeverArgs) -> Result<(), CliError> {
    let steps = plan::levers::LeverSteps {
        on_path_m: args.on_path,
        band_deg: args.band,
        speed_cap_mps: args.speed_cap,
        net_buoyancy_n: args.net,
    };
    let finite = [args.current, args.planner.current_direction, args.net];
    if !finite.iter().all(|v| v.is_finite()) || !(args.current >= 0.0) {
        return Err(CliError(
            "--current must be ≥ 0 and --current-direction, --net finite".into(),
        ));
    }
    let (config, mission) = args.planner.mission(args.current)?;
    let rows =
        plan::levers::levers(&config, &mission, &steps).map_err(|e| CliError(e.to_string()))?;
    if args.planner.json {
        let value = serde_json::json!({ "steps": steps, "current_mps": args.current,
            "current_direction_deg": args.planner.current_direction, "rows": rows });
        print!("{}", super::output::json(&value)?);
        return Ok(());
    }
    print!("{}", plan::levers::lever_markdown(&rows, None));
    Ok(())
}

fn trim(args: TrimArgs) -> Result<(), CliError> {
    for (name, values) in [("--nets", &args.nets), ("--currents", &args.currents)] {
        if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
            return Err(CliError(format!(
                "{name} must be finite numbers, got {values:?}"
            )));
        }
    }
    if args.currents.iter().any(|v| *v < 0.0) {
        return Err(CliError(format!(
            "--currents must be ≥ 0, got {:?}",
            args.currents
        )));
    }
    if !(args.min_net.is_finite() && args.planner.current_direction.is_finite()) {
        return Err(CliError(
            "--min-net and --current-direction must be finite".into(),
        ));
    }
    let (config, mission) = args.planner.mission(0.0)?;
    let currents: Vec<[f64; 3]> = args
        .currents
        .iter()
        .map(|v| {
            sim::current::OceanCurrent::horizontal(*v, args.planner.current_direction)
                .velocity_world()
        })
        .collect();
    let rows = plan::trim::sweep(&config, &mission, &args.nets, &currents)
        .map_err(|e| CliError(e.to_string()))?;
    let best = plan::trim::recommended(&rows, args.min_net);
    if args.planner.json {
        let value = serde_json::json!({ "rows": rows, "min_net_buoyancy_n": args.min_net, "recommended": best });
        print!("{}", super::output::json(&value)?);
        return Ok(());
    }
    println!("| current [m/s] | net buoyancy [N] | ballast [kg] | plan energy [Wh] | duration [s] | solve |");
    println!("|---|---|---|---|---|---|");
    for r in &rows {
        println!(
            "| {} | {} | {:.2} | {:.3} | {:.1} | {} ({:.0} s) |",
            r.current_mps,
            r.net_buoyancy_n,
            r.ballast_kg,
            r.energy_wh,
            r.duration_s,
            r.status,
            r.solve_time_s
        );
    }
    for b in &best {
        let first = rows
            .iter()
            .find(|r| r.current_mps == b.current_mps && r.converged);
        let saving = first.map(|f| (f.net_buoyancy_n, f.energy_wh - b.energy_wh));
        println!(
            "current {} m/s: least energy with ≥ {} N net buoyancy at {} N — ballast {:.2} kg, {:.3} Wh{}",
            b.current_mps,
            args.min_net,
            b.net_buoyancy_n,
            b.ballast_kg,
            b.energy_wh,
            saving.map(|(n, d)| format!(" ({d:.3} Wh less than at {n} N)")).unwrap_or_default()
        );
    }
    if best.is_empty() {
        println!(
            "no converged trim keeps ≥ {} N of net buoyancy",
            args.min_net
        );
    }
    Ok(())
}

fn convexity(args: ConvexityArgs) -> Result<(), CliError> {
    let params = super::load::vehicle_params(args.vehicle.as_deref())?;
    let model = uuv::Model::controller(&params).map_err(|e| CliError(e.to_string()))?;
    let test = report::study::convexity::convexity_test(&model.allocation())
        .map_err(|e| CliError::context(&params.name, e))?;
    if args.json {
        let json = serde_json::to_string(&test).map_err(|e| CliError(e.to_string()))?;
        println!("{json}");
    } else {
        print!("{}", test.markdown());
    }
    Ok(())
}
