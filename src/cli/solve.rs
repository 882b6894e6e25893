//! `eompc solve --case FILE`: solve one instance of the paper's NLP (or an array of them),
//! cold-started as the IPOPT fixtures were, and print the fixture's layout.

use std::path::PathBuf;

use mpc::{solve_case, CaseResult, SolveCase};
use ocp::{HessianMode, Settings};
use serde::Serialize;

use super::CliError;

/// Arguments of `eompc solve`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// JSON file: one object {variant, config, s_init, s_target, f_prev} or an array of them.
    #[arg(long, value_name = "FILE")]
    case: PathBuf,
    /// Print JSON (an object for an object in, an array for an array in).
    #[arg(long)]
    json: bool,
    /// Second derivatives of the dynamics: exact or dropped (Gauss–Newton).
    #[arg(long, value_enum, default_value = "exact")]
    hessian: HessianArg,
    /// Print the solver's iteration log to standard error.
    #[arg(long)]
    verbose: bool,
    /// Vehicle parameters (TOML); the embedded RexROV 2 preset by default.
    #[arg(long, value_name = "FILE")]
    vehicle: Option<PathBuf>,
}

/// `--hessian`: second derivatives of the dynamics exact, or dropped (Gauss–Newton).
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum HessianArg {
    /// Exact.
    Exact,
    /// Dropped (Gauss–Newton).
    GaussNewton,
}

#[derive(Serialize)]
#[serde(untagged)]
enum OneOrMany<T> {
    One(T),
    Many(Vec<T>),
}

/// The solver's settings of `eompc solve`: the IPOPT fixtures' iteration limit (3 000) and the
/// Hessian asked for.
pub fn settings(hessian: HessianArg, verbose: bool) -> Settings {
    Settings {
        hessian: match hessian {
            HessianArg::Exact => HessianMode::Exact,
            HessianArg::GaussNewton => HessianMode::GaussNewton,
        },
        verbose,
        max_iter: 3000,
        ..Settings::default()
    }
}

/// Solve each case cold on the controllers' model of `params`; an error names `label` (the
/// case file) and the case's index.
pub fn solve_cases(
    cases: &[SolveCase],
    params: &uuv::VehicleParams,
    settings: Settings,
    label: &str,
) -> Result<Vec<CaseResult>, CliError> {
    let model = uuv::Model::controller(params).map_err(|e| CliError(e.to_string()))?;
    cases
        .iter()
        .enumerate()
        .map(|(i, case)| {
            solve_case(&model, case, settings.clone())
                .map_err(|e| CliError(format!("{label} case {i}: {e}")))
        })
        .collect()
}

/// Run `eompc solve`.
pub fn run(args: Args) -> Result<(), CliError> {
    let text = std::fs::read_to_string(&args.case).map_err(|e| {
        CliError::context(format!("cannot read case file {}", args.case.display()), e)
    })?;
    let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
        CliError::context(
            format!("case file {} is not valid JSON", args.case.display()),
            e,
        )
    })?;
    let parse = |v: serde_json::Value, what: String| -> Result<SolveCase, CliError> {
        serde_json::from_value(v)
            .map_err(|e| CliError::context(format!("{} {what}", args.case.display()), e))
    };
    let (cases, many) = match value {
        serde_json::Value::Array(items) => (
            items
                .into_iter()
                .enumerate()
                .map(|(i, v)| parse(v, format!("element {i}")))
                .collect::<Result<Vec<_>, _>>()?,
            true,
        ),
        v => (vec![parse(v, "object".into())?], false),
    };
    let params = super::load::vehicle_params(args.vehicle.as_deref())?;
    let label = args.case.display().to_string();
    let results = solve_cases(
        &cases,
        &params,
        settings(args.hessian, args.verbose),
        &label,
    )?;
    if args.json {
        let out = if many {
            OneOrMany::Many(results)
        } else {
            OneOrMany::One(results.into_iter().next().unwrap())
        };
        println!(
            "{}",
            serde_json::to_string(&out).map_err(|e| CliError(e.to_string()))?
        );
    } else {
        for (case, r) in cases.iter().zip(&results) {
            println!(
                "{:8} {:8} status {:18} objective {:.10e} iterations {:3} time {:8.0} µs  f_T(0) = [{}]",
                case.variant.name(),
                format!("{:?}", case.config).to_lowercase(),
                r.status.to_string(),
                r.objective,
                r.iterations,
                r.solve_time_us,
                r.u.iter().map(|row| format!("{:.2}", row[0])).collect::<Vec<_>>().join(", ")
            );
        }
    }
    Ok(())
}
