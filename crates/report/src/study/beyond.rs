//! The report's "Beyond the study" section: the study's CO-MPC1 against EO-PF (the
//! energy-optimal path follower) on the same plant, path and currents, and the plan's bound
//! where it was computed — every sentence chosen by the numbers.

use std::fmt::Write as _;

use sim::closed_loop::Metrics;

/// The whole-mission plan's bound at one current.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanBound {
    /// Current speed (m/s).
    pub current_mps: f64,
    /// The plan's energy (Wh).
    pub energy_wh: f64,
    /// Its duration (s).
    pub duration_s: f64,
    /// The solver's status.
    pub status: String,
    /// Its KKT residual, recomputed outside the solver.
    pub kkt_residual: f64,
    /// The limits its independent check finds broken (none: within every limit).
    pub violations: Vec<String>,
}

/// A run's energy to the end of the path, if it got there.
fn to_end(m: &Metrics) -> Option<f64> {
    m.path
        .as_ref()
        .filter(|p| p.completed)
        .map(|p| p.energy_to_completion_wh)
}

fn cell(m: &Metrics) -> String {
    match (to_end(m), &m.path) {
        (Some(e), Some(p)) => format!(
            "{e:.2} Wh (at {:.1} s), cross-track max {:.3} m",
            p.completion_time_s, p.cross_track_max_m
        ),
        (None, Some(p)) => format!(
            "did not cover the path ({:.2} Wh over the run, cross-track max {:.3} m)",
            m.energy_wh, p.cross_track_max_m
        ),
        _ => format!("{:.2} Wh over the run", m.energy_wh),
    }
}

/// What EO-PF's runs in the report set on its embedded configuration: estimate the current
/// and predict with it. The study's controllers know no current, and neither does EO-PF's
/// model by default: in 0.9 m/s it then loses the path.
pub const FOLLOWER_OVERRIDES: [&str; 2] =
    ["estimator.enabled=true", "model.estimated_current=true"];

/// What a follower's run at one current is judged against.
#[derive(Clone, Copy)]
struct Yardstick<'a> {
    /// The current (m/s).
    c: f64,
    /// CO-MPC1's run there.
    co: Option<&'a Metrics>,
    /// The plan's bound there.
    bound: Option<&'a PlanBound>,
    corridor_m: f64,
    budget_s: f64,
}

impl Yardstick<'_> {
    /// What `who`'s run `f` says against CO-MPC1, the budget, the corridor and the bound.
    fn judge(&self, who: &str, f: &Metrics, sentences: &mut Vec<String>) {
        let Yardstick {
            c,
            co,
            bound,
            corridor_m,
            budget_s,
        } = *self;
        match (co.and_then(to_end), to_end(f)) {
            (Some(a), Some(b)) => sentences.push(format!(
                "At {c:.1} m/s {who} needs {:.1} % {} than CO-MPC1 to cover the path.",
                100.0 * (a - b).abs() / a,
                if b < a { "less" } else { "more" }
            )),
            (Some(_), None) => sentences.push(format!(
                "At {c:.1} m/s {who} did not cover the path; CO-MPC1 did."
            )),
            (None, Some(_)) => sentences.push(format!(
                "At {c:.1} m/s {who} covered the path and CO-MPC1 did not (within 0.1 m of its end \
                 when its run stopped)."
            )),
            (None, None) => sentences.push(format!(
                "At {c:.1} m/s neither {who} nor CO-MPC1 covered the path within the run."
            )),
        }
        if let Some(p) = f.path.as_ref().filter(|p| p.completed) {
            if p.completion_time_s > budget_s {
                sentences.push(format!(
                    "{who} covered it at {:.1} s, {:.2} s after the {budget_s:.2} s budget.",
                    p.completion_time_s,
                    p.completion_time_s - budget_s
                ));
            }
        }
        let off = f.path.as_ref().map_or(0.0, |p| p.cross_track_max_m);
        if off > corridor_m {
            let by = off - corridor_m;
            let by = if by < 0.01 {
                format!("{:.1} mm", 1e3 * by)
            } else {
                format!("{by:.3} m")
            };
            sentences.push(format!(
                "{who} left its {corridor_m} m corridor by up to {by}."
            ));
        }
        if let (Some(b), Some(e)) = (bound.filter(|b| b.violations.is_empty()), to_end(f)) {
            sentences.push(format!(
                "At {c:.1} m/s {who} spends {:.1} % {} the plan's bound.",
                100.0 * (e - b.energy_wh).abs() / b.energy_wh,
                if e >= b.energy_wh { "above" } else { "below" }
            ));
        }
    }
}

/// The bound's cell of the table.
fn bound_cell(bound: Option<&PlanBound>, plan_note: &str) -> String {
    bound.map_or(format!("– ({plan_note})"), |b| {
        format!(
            "{:.2} Wh over {:.1} s ({}, KKT {:.1e}, {})",
            b.energy_wh,
            b.duration_s,
            b.status,
            b.kkt_residual,
            if b.violations.is_empty() {
                "within every limit".to_string()
            } else {
                format!("outside: {}", b.violations.join(", "))
            }
        )
    })
}

/// The section: `study`, `follower` and `guided` are (current, metrics) of CO-MPC1, EO-PF on
/// its own schedule and EO-PF guided by the plan of that current; `bounds` the plans computed;
/// `plan_note` says why a current has none; `corridor_m` EO-PF's corridor; `budget_s` the time
/// budget (the reference's duration).
pub fn beyond_markdown(
    study: &[(f64, &Metrics)],
    follower: &[(f64, &Metrics)],
    guided: &[(f64, &Metrics)],
    bounds: &[PlanBound],
    plan_note: &str,
    corridor_m: f64,
    budget_s: f64,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "## Beyond the study\n\n\
         The same plant, path and currents with EO-PF (`--controller eo-pf`, \
         configs/controllers/eo-pf.toml with {}: it estimates the current and predicts with it, \
         which the study's controllers do not; its runs go on 20 s past the reference's end) \
         beside the study's CO-MPC1: on its own schedule (no plan), and guided by the \
         whole-mission plan of that current (`eompc plan`, `--plan`), whose energy is the bound. \
         Energies are to the end of the path (the run's energy when its projection reached the \
         path's end).\n",
        FOLLOWER_OVERRIDES.map(|o| format!("`--set {o}`")).join(" ")
    );
    let _ = writeln!(
        s,
        "| current (m/s) | CO-MPC1 | EO-PF, own schedule | EO-PF guided by the plan | EO-PF failed \
         solves (own / guided) | plan (bound) |\n|---|---|---|---|---|---|"
    );
    let mut sentences = Vec::new();
    for (c, f) in follower {
        let co = study.iter().find(|(sc, _)| sc == c).map(|(_, m)| *m);
        let bound = bounds.iter().find(|b| b.current_mps == *c);
        let g = guided.iter().find(|(gc, _)| gc == c).map(|(_, m)| *m);
        let _ = writeln!(
            s,
            "| {c:.1} | {} | {} | {} | {} / {} | {} |",
            co.map_or("–".to_string(), cell),
            cell(f),
            g.map_or(format!("– ({plan_note})"), cell),
            f.failures,
            g.map_or("–".to_string(), |g| g.failures.to_string()),
            bound_cell(bound, plan_note)
        );
        let at = Yardstick {
            c: *c,
            co,
            bound,
            corridor_m,
            budget_s,
        };
        at.judge("EO-PF", f, &mut sentences);
        if let Some(g) = g {
            at.judge("EO-PF guided by the plan", g, &mut sentences);
        }
        if let (Some(b), Some(m)) = (bound.filter(|b| b.violations.is_empty()), co) {
            let (e, how) = match to_end(m) {
                Some(e) => (e, "to the end of the path"),
                None => (m.energy_wh, "over its run, which did not cover the path"),
            };
            sentences.push(format!(
                "At {c:.1} m/s the plan's bound is {:.1} % {} CO-MPC1's energy ({how}).",
                100.0 * (e - b.energy_wh).abs() / e,
                if b.energy_wh <= e { "below" } else { "above" }
            ));
        }
        if let Some(b) = bound.filter(|b| !b.violations.is_empty()) {
            sentences.push(format!(
                "At {c:.1} m/s the plan breaks a limit ({}): it is no bound.",
                b.violations.join(", ")
            ));
        }
    }
    let _ = writeln!(s, "\n{}\n", sentences.join(" "));
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::synthetic;
    use sim::closed_loop::PathMetrics;

    /// Metrics of a synthetic run with the path metrics set: `energy` to the end if `covered`.
    fn metrics_with_path(energy: f64, covered: bool) -> Metrics {
        let rows = synthetic::rows(10, |_, _| {});
        let mut m = synthetic::run(mpc::Variant::CoMpc1, 0.0, rows, 0.0).metrics;
        m.energy_wh = energy;
        m.path = Some(PathMetrics {
            path_length_m: 117.0,
            completed: covered,
            completion_time_s: if covered { 420.0 } else { f64::NAN },
            cross_track_mae_m: 0.1,
            cross_track_max_m: 0.4,
            ground_speed_max_mps: 0.28,
            heading_error_max_deg: 10.0,
            energy_per_metre_wh: energy / 117.0,
            energy_to_completion_wh: if covered { energy } else { f64::NAN },
        });
        m
    }

    /// The section at 0 m/s with CO-MPC1's run `co`, EO-PF's own-schedule run `own` (no guided
    /// one), `bounds` and the budget `budget_s`, in a 0.5 m corridor.
    fn own_schedule_at_0(
        co: &Metrics,
        own: &Metrics,
        bounds: &[PlanBound],
        budget_s: f64,
    ) -> String {
        beyond_markdown(&[(0.0, co)], &[(0.0, own)], &[], bounds, "", 0.5, budget_s)
    }

    /// A converged bound of 66 Wh at 0 m/s within every limit.
    fn bound_of_66_wh() -> PlanBound {
        PlanBound {
            current_mps: 0.0,
            energy_wh: 66.0,
            duration_s: 423.0,
            status: "Solved".into(),
            kkt_residual: 1e-9,
            violations: Vec::new(),
        }
    }

    #[test]
    fn the_sentences_follow_the_numbers() {
        let (a, b) = (metrics_with_path(78.0, true), metrics_with_path(68.0, true));
        let bound = bound_of_66_wh();
        let text = own_schedule_at_0(&a, &b, &[bound.clone()], 419.5);
        assert!(text.contains("within every limit"), "{text}");
        // CO-MPC1 78 Wh to the end, the bound 66 Wh; then 80 Wh over a run short of the end
        assert!(
            text.contains(
                "the plan's bound is 15.4 % below CO-MPC1's energy (to the end of the path)"
            ),
            "{text}"
        );
        let short = metrics_with_path(80.0, false);
        let over = own_schedule_at_0(&short, &b, &[bound.clone()], 419.5);
        assert!(
            over.contains(
                "17.5 % below CO-MPC1's energy (over its run, which did not cover the path)"
            ),
            "{over}"
        );
        assert!(!text.contains("no bound"), "{text}");
        let broken = PlanBound {
            violations: vec!["heading error (deg) 5.4 > 2".into()],
            ..bound.clone()
        };
        let other = own_schedule_at_0(&a, &b, &[broken], 419.5);
        assert!(
            other.contains("heading error (deg) 5.4 > 2): it is no bound"),
            "{other}"
        );
        assert!(!other.contains("the plan's bound."), "{other}");
        assert!(!other.contains("the plan's bound is"), "{other}");
        assert!(text.contains("12.8 % less than CO-MPC1"), "{text}");
        assert!(
            text.contains("covered it at 420.0 s, 0.50 s after the 419.50 s budget"),
            "{text}"
        );
        assert!(text.contains("3.0 % above the plan's bound"), "{text}");
        assert!(!text.contains("corridor"), "{text}");
        let mut lost = metrics_with_path(30.0, false);
        lost.path.as_mut().unwrap().cross_track_max_m = 12.0;
        let text = beyond_markdown(
            &[(0.5, &a)],
            &[(0.5, &lost)],
            &[],
            &[],
            "not planned",
            0.5,
            423.0,
        );
        assert!(!text.contains("budget"), "{text}");
        assert!(
            text.contains("EO-PF did not cover the path; CO-MPC1 did"),
            "{text}"
        );
        assert!(
            text.contains("left its 0.5 m corridor by up to 11.500 m."),
            "{text}"
        );
        assert!(!text.contains("less than"), "{text}");
        let short = metrics_with_path(1.0, false);
        let text = own_schedule_at_0(&short, &short, &[], 423.0);
        assert!(
            text.contains("neither EO-PF nor CO-MPC1 covered the path")
                && !text.contains("corridor by"),
            "{text}"
        );
        assert!(!text.contains("guided by the plan spends"), "{text}");
    }

    #[test]
    fn the_guided_run_gets_its_own_column_and_sentences() {
        let (a, own) = (metrics_with_path(78.0, true), metrics_with_path(74.0, true));
        let guided = metrics_with_path(67.32, true);
        let bound = bound_of_66_wh();
        let text = beyond_markdown(
            &[(0.0, &a)],
            &[(0.0, &own)],
            &[(0.0, &guided)],
            &[bound],
            "",
            0.5,
            423.0,
        );
        assert!(text.contains("| 67.32 Wh (at 420.0 s)"), "{text}");
        assert!(
            text.contains("EO-PF guided by the plan needs 13.7 % less than CO-MPC1"),
            "{text}"
        );
        assert!(
            text.contains("EO-PF guided by the plan spends 2.0 % above the plan's bound"),
            "{text}"
        );
        assert!(
            text.contains("EO-PF spends 12.1 % above the plan's bound"),
            "{text}"
        );
        // without a guided run its cell says why
        let text = beyond_markdown(
            &[(0.0, &a)],
            &[(0.0, &own)],
            &[],
            &[],
            "not planned",
            0.5,
            423.0,
        );
        assert!(text.contains("| – (not planned) | 0 / – |"), "{text}");
        // half a millimetre out is said in millimetres, not as 0.000 m
        let mut edge = metrics_with_path(70.0, true);
        edge.path.as_mut().unwrap().cross_track_max_m = 0.5005;
        let text = own_schedule_at_0(&a, &edge, &[], 423.0);
        assert!(text.contains("corridor by up to 0.5 mm."), "{text}");
    }
}
