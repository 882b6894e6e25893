//! `eompc`: the command-line tool. Thin: parses arguments, calls the library crates, prints.

use clap::{Parser, Subcommand};
use eompc_cli::cli;
use std::process::ExitCode;

/// Energy-optimal model predictive control for underwater vehicles.
#[derive(Parser)]
#[command(name = "eompc", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Build a reference trajectory and print its summary (optionally write CSV and figures).
    Trajectory(cli::trajectory::Args),
    /// Run the plant in closed loop with a controller (or passive, `--controller idle`).
    Simulate(cli::simulate::Args),
    /// The study's experiment: 4 controllers × 3 currents, then tables, figures and a report.
    Reproduce(cli::reproduce::Args),
    /// A fault campaign: many runs under drawn faults, sharded or not, then `campaign merge`.
    Campaign(cli::campaign::Args),
    /// Benchmarks: `eompc bench solver` times the MPC solver on the CasADi baseline's closed loop.
    Bench(cli::bench::Args),
    /// Recompute a saved run's metrics from its log (`log.csv` and `run.toml`).
    Metrics(cli::metrics::Args),
    /// The whole inspection as one optimal-control problem: the energy bound (plan.csv, figures).
    Plan(cli::plan::Args),
    /// Solve one instance of the paper's NLP (or an array of them) from a JSON case file.
    Solve(cli::solve::Args),
    /// Analyses of the problem: `eompc analyze convexity` runs the convexity test of §4.1.
    Analyze(cli::analyze::Args),
    /// The controller as a real-time ROS 2 node (pose_gt in, thrusters/id_<i>/input out).
    Node(cli::node::Args),
    /// The plant as a ROS 2 node (publishes pose_gt, takes the thruster inputs).
    SimNode(cli::sim_node::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Trajectory(args) => cli::trajectory::run(args),
        Command::Simulate(args) => cli::simulate::run(args),
        Command::Solve(args) => cli::solve::run(args),
        Command::Plan(args) => cli::plan::run(args),
        Command::Metrics(args) => cli::metrics::run(args),
        Command::Bench(args) => cli::bench::run(args),
        Command::Reproduce(args) => cli::reproduce::run(args),
        Command::Campaign(args) => cli::campaign::run(args),
        Command::Analyze(args) => cli::analyze::run(args),
        Command::Node(args) => cli::node::run(args),
        Command::SimNode(args) => cli::sim_node::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("eompc: error: {err}");
            ExitCode::from(2)
        }
    }
}
