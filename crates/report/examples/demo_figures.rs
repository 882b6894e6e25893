//! Run the four controllers at the three currents for a short time (Gauss–Newton Hessian, to
//! be quick) and render every table and figure of the reproduction into a folder.
//!
//! `cargo run -p report --release --example demo_figures -- [SECONDS|full] [DIR]`
//! (defaults: 60 s, `target/demo-figures`; `full` runs the whole trajectory).

use mpc::{Controller, ControllerConfig, Variant, PAPER_CONFIGS};
use report::figures::{write_figures, FigureOptions};
use report::reproduction::{Reproduction, RunData, BLUE_ENDEAVOUR_NOTE};
use report::tables::write_tables;
use sim::closed_loop::{run, Policy, Scenario};
use sim::current::OceanCurrent;
use sim::plant::PlantConfig;
use std::path::PathBuf;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let duration: Option<f64> = match args.next().as_deref() {
        None => Some(60.0),
        Some("full") => None,
        Some(s) => Some(s.parse()?),
    };
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "target/demo-figures".into()));
    let params = uuv::VehicleParams::rexrov2()?;
    let preset = trajectory::preset("blue-endeavour")?;
    let path = preset.trajectory()?;
    let pen = trajectory::Site::blue_endeavour()?.net_pen;
    let mut runs = vec![];
    for current in report::paper::PAPER_CURRENTS_MPS {
        for variant in Variant::ALL {
            let (_, text) = PAPER_CONFIGS
                .iter()
                .find(|(v, _)| *v == variant)
                .ok_or("no embedded configuration")?;
            let config = ControllerConfig::with_overrides(
                text,
                variant.slug(),
                &["solver.hessian=gauss-newton".to_string()],
            )?;
            let mut policy = Policy::Mpc(Box::new(Controller::new(config, &params)?));
            let scenario = Scenario {
                plant: PlantConfig {
                    current: OceanCurrent::horizontal(current, 90.0),
                    ..PlantConfig::default()
                },
                duration,
                ..Scenario::default()
            };
            let started = Instant::now();
            let out = run(&mut policy, &path, &scenario, &params, &mut |_, _| {})?;
            eprintln!(
                "{} at {current} m/s: {:.1} s, energy {:.2} Wh, position MAE {:.3} m",
                variant.name(),
                started.elapsed().as_secs_f64(),
                out.metrics.energy_command_wh,
                out.metrics.position_mae_m
            );
            runs.push(RunData::new(variant, current, out));
        }
    }
    let reproduction = Reproduction::new(runs, pen, BLUE_ENDEAVOUR_NOTE)?;
    let tables = write_tables(&reproduction, &dir.join("tables"))?;
    let figures = write_figures(
        &reproduction,
        &params,
        &dir.join("figures"),
        &FigureOptions::default(),
    )?;
    for table in &tables {
        println!("{}", table.markdown);
    }
    let test = report::convexity::convexity_test(&params.allocation_matrix())?;
    println!("{}", test.markdown());
    for f in &figures {
        println!("{}", f.png.display());
    }
    Ok(())
}
