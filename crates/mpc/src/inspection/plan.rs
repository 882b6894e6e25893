//! A mission plan as data: per stage k the time t_k, the progress σ_k along the path, the
//! state ζ_k and the thrust f_k held until t_{k+1} (the last stage has none). Written as
//! `plan.csv` by `eompc plan` and read back by the path follower, which looks its guidance
//! up by time or by progress.

use std::fmt;
use std::io::Write;
use std::path::Path;

use uuv::{NU, NX};

/// The state columns, named as in a run's log.
const STATE_NAMES: [&str; 12] = [
    "x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r",
];

/// A planned mission.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// t_k (s), increasing from 0.
    pub t: Vec<f64>,
    /// σ_k (m along the path), non-decreasing.
    pub sigma: Vec<f64>,
    /// ζ_k.
    pub states: Vec<[f64; NX]>,
    /// f_k (N), one fewer than the stages.
    pub thrust: Vec<[f64; NU]>,
    /// Σ_j P_j(f_k) of Eq. 34 (W), as the thrust.
    pub power_w: Vec<f64>,
}

/// Why a plan file cannot be used.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanError {
    /// The file.
    pub file: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file, self.message)
    }
}

impl std::error::Error for PlanError {}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// Linear interpolation in a sorted abscissa `xs` (clamped at the ends): the index of the
/// interval and the weight of its right end.
fn locate(xs: &[f64], x: f64) -> (usize, f64) {
    let n = xs.len();
    if n < 2 || x <= xs[0] {
        return (0, 0.0);
    }
    if x >= xs[n - 1] {
        return (n - 2, 1.0);
    }
    let i = xs.partition_point(|v| *v <= x).clamp(1, n - 1) - 1;
    let w = if xs[i + 1] > xs[i] {
        (x - xs[i]) / (xs[i + 1] - xs[i])
    } else {
        0.0
    };
    (i, w)
}

fn mix<const N: usize>(a: &[f64; N], b: &[f64; N], w: f64) -> [f64; N] {
    core::array::from_fn(|i| a[i] + w * (b[i] - a[i]))
}

impl Plan {
    /// Its duration t_N (s).
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// σ at time t (the plan's schedule), linear between stages.
    pub fn sigma_at_time(&self, t: f64) -> f64 {
        let (i, w) = locate(&self.t, t);
        self.sigma[i] + w * (self.sigma[(i + 1).min(self.sigma.len() - 1)] - self.sigma[i])
    }

    /// ζ at time t, linear between stages.
    pub fn state_at_time(&self, t: f64) -> [f64; NX] {
        let (i, w) = locate(&self.t, t);
        mix(
            &self.states[i],
            &self.states[(i + 1).min(self.states.len() - 1)],
            w,
        )
    }

    /// The thrust held at time t (zero-order hold; the last one after the end).
    pub fn thrust_at_time(&self, t: f64) -> [f64; NU] {
        if self.thrust.is_empty() {
            return [0.0; NU];
        }
        let (i, w) = locate(&self.t, t);
        let k = if w >= 1.0 { i + 1 } else { i };
        self.thrust[k.min(self.thrust.len() - 1)]
    }

    /// Write `plan.csv` to `path` (through a temporary file renamed into place).
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        let tmp = path.with_extension("csv.tmp");
        {
            let mut w = std::io::BufWriter::new(std::fs::File::create(&tmp)?);
            let mut header = vec!["t".to_string(), "s".to_string()];
            header.extend(STATE_NAMES.iter().map(|s| s.to_string()));
            header.extend((1..=NU).map(|j| format!("thrust_{j}_n")));
            header.push("power_w".into());
            writeln!(w, "{}", header.join(","))?;
            for k in 0..self.t.len() {
                let mut f = vec![num(self.t[k]), num(self.sigma[k])];
                f.extend(self.states[k].iter().map(|v| num(*v)));
                match self.thrust.get(k) {
                    Some(thrust) => {
                        f.extend(thrust.iter().map(|v| num(*v)));
                        f.push(num(self.power_w[k]));
                    }
                    None => f.extend(std::iter::repeat_n(String::new(), NU + 1)),
                }
                writeln!(w, "{}", f.join(","))?;
            }
            w.flush()?;
        }
        std::fs::rename(&tmp, path)
    }

    /// Read a `plan.csv`.
    pub fn read_csv(path: &Path) -> Result<Plan, PlanError> {
        let file = path.display().to_string();
        let err = |message: String| PlanError {
            file: file.clone(),
            message,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err(format!("cannot read: {e}")))?;
        let mut lines = text.lines();
        let header: Vec<&str> = lines
            .next()
            .ok_or(err("empty file".into()))?
            .split(',')
            .collect();
        let expected = 2 + NX + NU + 1;
        if header.len() != expected || header[0] != "t" || header[1] != "s" {
            return Err(err(format!(
                "expected the columns t, s, the 12 states, thrust_1_n … thrust_6_n, power_w; got {}",
                header.join(",")
            )));
        }
        let mut plan = Plan {
            t: vec![],
            sigma: vec![],
            states: vec![],
            thrust: vec![],
            power_w: vec![],
        };
        for (i, line) in lines.enumerate() {
            let line_no = i + 2;
            let fields: Vec<&str> = line.split(',').collect();
            if fields.len() != expected {
                return Err(err(format!(
                    "line {line_no}: {} fields, expected {expected}",
                    fields.len()
                )));
            }
            let value = |j: usize| -> Result<f64, PlanError> {
                let s = fields[j];
                if s.is_empty() {
                    return Ok(f64::NAN);
                }
                s.parse().map_err(|_| {
                    err(format!(
                        "line {line_no}: `{}` is not a number: '{s}'",
                        header[j]
                    ))
                })
            };
            let t = value(0)?;
            let sigma = value(1)?;
            if !(t.is_finite() && sigma.is_finite()) {
                return Err(err(format!("line {line_no}: t and s must be numbers")));
            }
            if plan.t.last().is_some_and(|last| t <= *last) {
                return Err(err(format!("line {line_no}: t must increase")));
            }
            let mut state = [0.0; NX];
            for (j, v) in state.iter_mut().enumerate() {
                *v = value(2 + j)?;
            }
            if state.iter().any(|v| !v.is_finite()) {
                return Err(err(format!("line {line_no}: a state is not a number")));
            }
            let mut thrust = [0.0; NU];
            for (j, v) in thrust.iter_mut().enumerate() {
                *v = value(2 + NX + j)?;
            }
            plan.t.push(t);
            plan.sigma.push(sigma);
            plan.states.push(state);
            if thrust.iter().all(|v| v.is_finite()) {
                plan.thrust.push(thrust);
                plan.power_w.push(value(2 + NX + NU)?);
            }
        }
        if plan.t.len() < 2 || plan.thrust.len() + 1 != plan.t.len() {
            return Err(err(
                "a plan needs two stages or more, each but the last with its thrust".into(),
            ));
        }
        Ok(plan)
    }
}
