//! Everything `eompc reproduce` writes after its runs: tables, figures, the convexity test,
//! the findings and `report.md`, from the runs alone (with the vehicle they flew).

use std::path::{Path, PathBuf};

use sim::experiment::RunResult;
use uuv::VehicleParams;

use super::convexity::convexity_test;
use super::figures::{write_figures, FigureOptions};
use super::findings::findings;
use super::report::{write_report, ReportContext};
use super::reproduction::{Reproduction, ReproductionError, BLUE_ENDEAVOUR_NOTE};
use super::setup::setup_markdown;
use super::tables::write_tables;
use crate::error::ReportError;

/// How the runs were made, for the report's first lines.
#[derive(Debug, Clone, Default)]
pub struct RunContext {
    /// The command line.
    pub command: String,
    /// The `--set` overrides of every controller.
    pub overrides: Vec<String>,
    /// Wall time of all runs, and of the plans of "Beyond the study" if it was run (s).
    pub wall_s: f64,
    /// Parallel jobs.
    pub jobs: usize,
    /// The "Beyond the study" section, when it was run.
    pub beyond_markdown: Option<String>,
}

fn write_text(path: &Path, text: &str) -> Result<(), ReproductionError> {
    let tmp = path.with_extension("tmp");
    let failed = |file: &Path, e: std::io::Error| {
        ReproductionError::Write(ReportError {
            file: file.display().to_string(),
            message: e.to_string(),
        })
    };
    std::fs::write(&tmp, text).map_err(|e| failed(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| failed(path, e))
}

fn json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string_pretty(value).unwrap_or_default() + "\n"
}

/// Write the study's report of `runs` into `dir`; returns the path of `report.md`.
pub fn write_study(
    dir: &Path,
    runs: Vec<RunResult>,
    params: &VehicleParams,
    context: &RunContext,
) -> Result<PathBuf, ReproductionError> {
    let site = trajectory::Site::blue_endeavour().map_err(|e| {
        ReproductionError::Write(ReportError {
            file: "the Blue Endeavour site".into(),
            message: e.to_string(),
        })
    })?;
    let path_summary = runs.first().and_then(|r| {
        let reference = r.spec.scenario.reference.load().ok()?;
        reference.trajectory().map(|t| t.summary())
    });
    let repro = Reproduction::new(runs, site.net_pen, BLUE_ENDEAVOUR_NOTE)?;
    let found = findings(&repro, params);
    let tables = write_tables(&repro, &dir.join("tables"))?;
    let power_bound = repro
        .runs()
        .first()
        .and_then(|r| r.controller_config())
        .map_or(FigureOptions::default().power_bound_w, |c| {
            c.constraints.power_max
        });
    let figures = write_figures(
        &repro,
        params,
        &dir.join("figures"),
        &FigureOptions {
            power_bound_w: power_bound,
        },
    )?;
    let model = uuv::Model::controller(params).map_err(|e| {
        ReproductionError::Write(ReportError {
            file: "convexity.md".into(),
            message: e.to_string(),
        })
    })?;
    let convexity = convexity_test(&model.allocation()).map_err(|e| {
        ReproductionError::Write(ReportError {
            file: "convexity.md".into(),
            message: e.to_string(),
        })
    })?;
    write_text(&dir.join("convexity.md"), &convexity.markdown())?;
    write_text(&dir.join("convexity.json"), &json(&convexity))?;
    write_text(&dir.join("findings.json"), &json(&found))?;
    let report_context = ReportContext {
        command: context.command.clone(),
        setup_markdown: setup_markdown(&repro, params, path_summary.as_ref(), &context.overrides),
        wall_s: context.wall_s,
        jobs: context.jobs,
        beyond_markdown: context.beyond_markdown.clone(),
    };
    Ok(write_report(
        dir,
        &repro,
        &tables,
        &figures,
        &convexity,
        &found,
        &report_context,
    )?)
}
