//! `report.md` of a reproduction: what was run, Tables 3–7 beside the paper's, the figures,
//! the convexity test, and the study's findings checked against our runs.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::draw::figure::FigureFiles;
use crate::study::convexity::ConvexityTest;
use crate::study::findings::{to_markdown, Finding};
use crate::study::reproduction::Reproduction;
use crate::study::tables::WrittenTable;
use crate::ReportError;

/// What the report says about how the runs were made (Markdown, built by the caller).
#[derive(Debug, Clone, Default)]
pub struct ReportContext {
    /// The command line that produced it.
    pub command: String,
    /// Bullet list: vehicle, plant, trajectory, controllers, options, currents.
    pub setup_markdown: String,
    /// Wall time of all runs, and of the plans of "Beyond the study" if it was run (s).
    pub wall_s: f64,
    /// Parallel jobs.
    pub jobs: usize,
    /// The "Beyond the study" section, when it was run.
    pub beyond_markdown: Option<String>,
}

fn relative(base: &Path, p: &Path) -> String {
    p.strip_prefix(base).unwrap_or(p).display().to_string()
}

/// Write `dir/report.md` (atomically) and return its path.
pub fn write_report(
    dir: &Path,
    reproduction: &Reproduction,
    tables: &[WrittenTable],
    figures: &[FigureFiles],
    convexity: &ConvexityTest,
    findings: &[Finding],
    context: &ReportContext,
) -> Result<PathBuf, ReportError> {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Reproduction of the study: energy-optimal MPC for a UUV inspecting a fish net-pen\n\n\
         Produced by `{}`: {} closed-loop runs of the study{} in {:.1} s of wall time on {} \
         parallel jobs.\n",
        context.command,
        reproduction.runs().len(),
        if context.beyond_markdown.is_some() {
            " and \"Beyond the study\" (its runs and any plans)"
        } else {
            ""
        },
        context.wall_s,
        context.jobs
    );
    let _ = writeln!(
        s,
        "## What was run\n\n{}\n",
        context.setup_markdown.trim_end()
    );
    let _ = writeln!(
        s,
        "## The study's findings in our runs\n\n{}",
        to_markdown(findings)
    );
    if let Some(beyond) = &context.beyond_markdown {
        let _ = writeln!(s, "{}\n", beyond.trim_end());
    }
    let _ = writeln!(s, "## Tables 3–7: ours beside the paper's\n");
    for t in tables {
        let _ = writeln!(s, "{}\n", t.markdown.trim_end());
    }
    let _ = writeln!(s, "## Figures\n");
    for f in figures {
        let name = f
            .png
            .file_stem()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "### {name}\n\n![{name}]({})\n\n(SVG: [{}]({}))\n",
            relative(dir, &f.png),
            relative(dir, &f.svg),
            relative(dir, &f.svg)
        );
    }
    let _ = writeln!(s, "{}\n", convexity.markdown().trim_end());
    let _ = writeln!(s, "## Runs and solver\n");
    let _ = writeln!(
        s,
        "| controller | current (m/s) | energy, command (Wh) | energy, actual (Wh) | peak power (W) | \
         power bound active | solve median (µs) | solve p99 (µs) | median iterations | failures |\n\
         |---|---|---|---|---|---|---|---|---|---|"
    );
    for r in reproduction.runs() {
        let m = &r.metrics;
        let _ = writeln!(
            s,
            "| {} | {:.1} | {:.2} | {:.2} | {:.0} | {:.1} % | {:.0} | {:.0} | {:.0} | {} |",
            crate::study::reproduction::variant_of(r).name(),
            r.current_mps(),
            m.energy_command_wh,
            m.energy_wh,
            m.peak_power_w,
            100.0 * m.power_constraint_active_fraction,
            m.solve_time_median_us,
            m.solve_time_p99_us,
            m.iterations_median,
            m.failures
        );
    }
    let path = dir.join("report.md");
    let tmp = dir.join("report.md.tmp");
    std::fs::write(&tmp, s).map_err(|e| ReportError {
        file: tmp.display().to_string(),
        message: e.to_string(),
    })?;
    std::fs::rename(&tmp, &path).map_err(|e| ReportError {
        file: path.display().to_string(),
        message: e.to_string(),
    })?;
    Ok(path)
}
