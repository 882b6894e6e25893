//! A log on disk: `log.csv` (a header row, one row per control step, then one `end` row with
//! the plant's final state and energy) and `run.toml` beside it (the policy and the scenario).
//! Numbers are written in Rust's shortest round-trip form, so reading a log back gives the
//! very same numbers; a non-finite value is an empty field.

use std::collections::HashMap;
use std::fmt;
use std::io::Write;
use std::path::Path;

use mpc::{CommandSource, FailureAction, StepStatus};
use serde::{Deserialize, Serialize};
use uuv::power::PowerModel;

use super::log::{EndState, Log, LogRow};
use crate::scenario::Scenario;

/// The rows of a run.
pub const LOG_FILE: &str = "log.csv";
/// The policy and the scenario of a run.
pub const RUN_FILE: &str = "run.toml";

const STATE_NAMES: [&str; 12] = [
    "x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r",
];
const ERROR_NAMES: [&str; 4] = [
    "position_error_m",
    "orientation_error_deg",
    "linear_velocity_error_mps",
    "angular_velocity_error_radps",
];
const TAIL_NAMES: [&str; 19] = [
    "total_power_w",
    "system_power_w",
    "planned_power_max_w",
    "energy_wh",
    "status",
    "solver_status",
    "iterations",
    "solve_time_us",
    "predicted_cost",
    "bounds_relaxed",
    "source",
    "power_bound_reached",
    "max_iter",
    "deadline_missed",
    "failure_action",
    "measurement",
    CURRENT_ESTIMATE_NAMES[0],
    CURRENT_ESTIMATE_NAMES[1],
    CURRENT_ESTIMATE_NAMES[2],
];
/// The controller's current estimate (added after the first logs: absent reads as none).
const CURRENT_ESTIMATE_NAMES: [&str; 3] = [
    "current_estimate_x_mps",
    "current_estimate_y_mps",
    "current_estimate_z_mps",
];
/// The `status` of the row after the last step.
const END: &str = "end";

/// The columns of `log.csv`, in order.
pub fn columns() -> Vec<String> {
    let mut c: Vec<String> = vec!["t".into()];
    c.extend(STATE_NAMES.iter().map(|s| s.to_string()));
    c.extend(STATE_NAMES.iter().map(|s| format!("ref_{s}")));
    c.extend(ERROR_NAMES.iter().map(|s| s.to_string()));
    c.extend((1..=6).map(|j| format!("command_{j}_n")));
    c.extend((1..=6).map(|j| format!("thrust_{j}_n")));
    c.extend((1..=6).map(|j| format!("power_{j}_w")));
    c.extend(TAIL_NAMES.iter().map(|s| s.to_string()));
    c
}

/// Why a log cannot be read.
#[derive(Debug)]
pub struct LogError {
    /// The file.
    pub file: String,
    /// What is wrong (with the line number where there is one).
    pub message: String,
}

impl fmt::Display for LogError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file, self.message)
    }
}

impl std::error::Error for LogError {}

/// `run.toml`.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RunFile {
    policy: String,
    interval_s: f64,
    power: PowerModel,
    scenario: Scenario,
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// The word of a step status in the log.
pub fn status_name(status: Option<StepStatus>) -> &'static str {
    match status {
        None => "idle",
        Some(StepStatus::Solved) => "solved",
        Some(StepStatus::Failed) => "failed",
        Some(StepStatus::DeadlineIterate) => "deadline_iterate",
        Some(StepStatus::RejectedInput) => "rejected_input",
    }
}

fn source_name(source: Option<CommandSource>) -> String {
    match source {
        None => "none".into(),
        Some(CommandSource::Solution) => "solution".into(),
        Some(CommandSource::PreviousPlan(k)) => format!("previous_plan_{k}"),
        Some(CommandSource::Zero) => "zero".into(),
    }
}

/// The word of Algorithm 5's action in the log.
pub fn failure_action_name(action: Option<FailureAction>) -> &'static str {
    match action {
        None => "none",
        Some(FailureAction::RaiseIterationLimit) => "raise_iteration_limit",
        Some(FailureAction::RelaxBounds) => "relax_bounds",
        Some(FailureAction::ColdStart) => "cold_start",
    }
}

fn parse_failure_action(s: &str, line: u64) -> Result<Option<FailureAction>, String> {
    [
        None,
        Some(FailureAction::RaiseIterationLimit),
        Some(FailureAction::RelaxBounds),
        Some(FailureAction::ColdStart),
    ]
    .into_iter()
    .find(|a| failure_action_name(*a) == s)
    .ok_or(format!("line {line}: unknown failure action '{s}'"))
}

fn row_fields(r: &LogRow) -> Vec<String> {
    let mut f: Vec<String> = vec![num(r.t)];
    f.extend(r.state.iter().chain(&r.reference).map(|v| num(*v)));
    f.extend(
        [
            r.position_error_m,
            r.orientation_error_deg,
            r.linear_velocity_error_mps,
            r.angular_velocity_error_radps,
        ]
        .map(num),
    );
    f.extend(
        r.command
            .iter()
            .chain(&r.thrust)
            .chain(&r.thruster_power_w)
            .map(|v| num(*v)),
    );
    f.extend(
        [
            r.total_power_w,
            r.system_power_w,
            r.planned_power_max_w,
            r.energy_wh,
        ]
        .map(num),
    );
    f.push(status_name(r.status).into());
    f.push(r.solver_status.clone());
    f.push(r.iterations.to_string());
    f.push(num(r.solve_time_us));
    f.push(num(r.predicted_cost));
    f.push(r.bounds_relaxed.to_string());
    f.push(source_name(r.source));
    f.push(r.power_bound_reached.to_string());
    f.push(r.max_iter.to_string());
    f.push(r.deadline_missed.to_string());
    f.push(failure_action_name(r.failure_action).into());
    f.push(r.measurement.name().into());
    f.extend(r.current_estimate_mps.map(num));
    f
}

fn end_fields(e: &EndState) -> Vec<String> {
    let n = columns().len();
    let mut f = vec![String::new(); n];
    f[0] = num(e.t);
    for (i, v) in e.state.iter().enumerate() {
        f[1 + i] = num(*v);
    }
    let tail = n - TAIL_NAMES.len();
    f[tail + 3] = num(e.energy_wh);
    f[tail + 4] = END.into();
    f
}

/// Write `path` through a temporary file beside it, renamed into place.
pub(crate) fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = std::path::PathBuf::from(tmp);
    {
        let mut w = std::io::BufWriter::new(std::fs::File::create(&tmp)?);
        write(&mut w)?;
        w.flush()?;
    }
    std::fs::rename(&tmp, path)
}

impl Log {
    /// Write `log.csv` and `run.toml` into `dir` (created), each through a temporary file
    /// renamed into place, so an error never leaves half a log.
    pub fn write(&self, dir: &Path) -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        self.write_csv(&dir.join(LOG_FILE))?;
        let run = RunFile {
            policy: self.policy.clone(),
            interval_s: self.interval_s,
            power: self.power,
            scenario: self.scenario.clone(),
        };
        let text = toml::to_string(&run).map_err(std::io::Error::other)?;
        write_atomically(&dir.join(RUN_FILE), |w| {
            writeln!(
                w,
                "# eompc run: the policy and the scenario of {LOG_FILE} beside it"
            )?;
            w.write_all(text.as_bytes())
        })
    }

    /// Write only `log.csv` to `path`.
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        write_atomically(path, |w| {
            writeln!(w, "{}", columns().join(","))?;
            for r in &self.rows {
                writeln!(w, "{}", row_fields(r).join(","))?;
            }
            writeln!(w, "{}", end_fields(&self.end).join(","))
        })
    }

    /// Read a run folder written by [`Log::write`].
    pub fn read(dir: &Path) -> Result<Log, LogError> {
        let run_path = dir.join(RUN_FILE);
        let err = |file: &Path, message: String| LogError {
            file: file.display().to_string(),
            message,
        };
        let text = std::fs::read_to_string(&run_path)
            .map_err(|e| err(&run_path, format!("cannot read: {e}")))?;
        let run: RunFile = toml::from_str(&text)
            .map_err(|e: toml::de::Error| err(&run_path, e.message().to_string()))?;
        run.scenario
            .validate()
            .map_err(|e| err(&run_path, e.to_string()))?;
        let csv_path = dir.join(LOG_FILE);
        let (rows, end) = read_rows(&csv_path).map_err(|m| err(&csv_path, m))?;
        Ok(Log {
            policy: run.policy,
            interval_s: run.interval_s,
            power: run.power,
            scenario: run.scenario,
            rows,
            end,
        })
    }
}

/// The fields of one CSV record by column name.
struct Record<'a> {
    at: &'a HashMap<String, usize>,
    fields: &'a csv::StringRecord,
    line: u64,
}

impl Record<'_> {
    fn text(&self, name: &str) -> Result<&str, String> {
        let i = self.at.get(name).ok_or(format!("no column `{name}`"))?;
        Ok(self.fields.get(*i).unwrap_or(""))
    }

    fn number(&self, name: &str) -> Result<f64, String> {
        let s = self.text(name)?;
        if s.is_empty() {
            return Ok(f64::NAN);
        }
        s.parse()
            .map_err(|_| format!("line {}: `{name}` is not a number: '{s}'", self.line))
    }

    fn numbers<const N: usize>(&self, names: &[String]) -> Result<[f64; N], String> {
        let mut out = [0.0; N];
        for (v, name) in out.iter_mut().zip(names) {
            *v = self.number(name)?;
        }
        Ok(out)
    }

    /// A column added after the first logs were written: absent reads as `default`.
    fn text_or<'b>(&'b self, name: &str, default: &'b str) -> &'b str {
        match self.at.get(name) {
            Some(_) => self.text(name).unwrap_or(default),
            None => default,
        }
    }

    fn flag(&self, name: &str) -> Result<bool, String> {
        match self.text(name)? {
            "true" => Ok(true),
            "false" | "" => Ok(false),
            s => Err(format!(
                "line {}: `{name}` is not true/false: '{s}'",
                self.line
            )),
        }
    }
}

fn parse_status(s: &str, line: u64) -> Result<Option<StepStatus>, String> {
    match s {
        "idle" => Ok(None),
        "solved" => Ok(Some(StepStatus::Solved)),
        "failed" => Ok(Some(StepStatus::Failed)),
        "deadline_iterate" => Ok(Some(StepStatus::DeadlineIterate)),
        "rejected_input" => Ok(Some(StepStatus::RejectedInput)),
        other => Err(format!("line {line}: unknown status '{other}'")),
    }
}

fn parse_source(s: &str, line: u64) -> Result<Option<CommandSource>, String> {
    match s {
        "none" => Ok(None),
        "solution" => Ok(Some(CommandSource::Solution)),
        "zero" => Ok(Some(CommandSource::Zero)),
        other => other
            .strip_prefix("previous_plan_")
            .and_then(|k| k.parse().ok())
            .map(|k| Some(CommandSource::PreviousPlan(k)))
            .ok_or(format!("line {line}: unknown source '{other}'")),
    }
}

fn read_rows(path: &Path) -> Result<(Vec<LogRow>, EndState), String> {
    let mut reader = csv::Reader::from_path(path).map_err(|e| format!("cannot read: {e}"))?;
    let at: HashMap<String, usize> = reader
        .headers()
        .map_err(|e| e.to_string())?
        .iter()
        .enumerate()
        .map(|(i, h)| (h.to_string(), i))
        .collect();
    let cols = columns();
    let state_cols = &cols[1..13];
    let ref_cols = &cols[13..25];
    let cmd_cols = &cols[29..35];
    let thrust_cols = &cols[35..41];
    let power_cols = &cols[41..47];
    let mut rows = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let fields = record.map_err(|e| e.to_string())?;
        let line = i as u64 + 2;
        let r = Record {
            at: &at,
            fields: &fields,
            line,
        };
        let status_text = r.text("status")?;
        if status_text == END {
            let state: [f64; 12] = r.numbers(state_cols)?;
            let end = EndState {
                t: r.number("t")?,
                state,
                velocity_world: uuv::kinematics::world_velocity(&state),
                energy_wh: r.number("energy_wh")?,
            };
            return Ok((rows, end));
        }
        rows.push(LogRow {
            t: r.number("t")?,
            state: r.numbers(state_cols)?,
            reference: r.numbers(ref_cols)?,
            position_error_m: r.number(ERROR_NAMES[0])?,
            orientation_error_deg: r.number(ERROR_NAMES[1])?,
            linear_velocity_error_mps: r.number(ERROR_NAMES[2])?,
            angular_velocity_error_radps: r.number(ERROR_NAMES[3])?,
            command: r.numbers(cmd_cols)?,
            thrust: r.numbers(thrust_cols)?,
            thruster_power_w: r.numbers(power_cols)?,
            total_power_w: r.number("total_power_w")?,
            system_power_w: r.number("system_power_w")?,
            planned_power_max_w: r.number("planned_power_max_w")?,
            power_bound_reached: r.flag("power_bound_reached")?,
            energy_wh: r.number("energy_wh")?,
            status: parse_status(status_text, line)?,
            solver_status: r.text("solver_status")?.to_string(),
            iterations: r
                .text("iterations")?
                .parse()
                .map_err(|_| format!("line {line}: `iterations` is not a count"))?,
            solve_time_us: r.number("solve_time_us")?,
            predicted_cost: r.number("predicted_cost")?,
            bounds_relaxed: r.flag("bounds_relaxed")?,
            source: parse_source(r.text("source")?, line)?,
            max_iter: r
                .text_or("max_iter", "0")
                .parse()
                .map_err(|_| format!("line {line}: `max_iter` is not a count"))?,
            deadline_missed: r.at.contains_key("deadline_missed") && r.flag("deadline_missed")?,
            failure_action: parse_failure_action(r.text_or("failure_action", "none"), line)?,
            measurement: r
                .text_or("measurement", "fresh")
                .parse()
                .map_err(|e| format!("line {line}: {e}"))?,
            current_estimate_mps: {
                let mut c = [f64::NAN; 3];
                for (v, name) in c.iter_mut().zip(CURRENT_ESTIMATE_NAMES) {
                    if r.at.contains_key(name) {
                        *v = r.number(name)?;
                    }
                }
                c
            },
        });
    }
    Err("no `end` row: the log was cut short".into())
}
