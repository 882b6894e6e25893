//! The study's findings (SPEC §7) checked against our runs: for each, whether our reproduction
//! shows it, the numbers, and why it differs where it does.

use mpc::Variant;
use serde::Serialize;
use sim::closed_loop::{LogRow, Metrics};

/// One run, as the findings need it.
#[derive(Clone, Copy)]
pub struct RunView<'a> {
    /// The controller.
    pub variant: Variant,
    /// Current speed (m/s).
    pub current_mps: f64,
    /// Its metrics.
    pub metrics: &'a Metrics,
    /// Its log.
    pub rows: &'a [LogRow],
}

/// Whether a finding holds in our runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Our runs show it.
    Shown,
    /// Partly: some currents or some of its claims.
    Partly,
    /// Our runs do not show it.
    NotShown,
}

impl Verdict {
    /// A word for the report.
    pub fn label(self) -> &'static str {
        match self {
            Verdict::Shown => "shown",
            Verdict::Partly => "partly shown",
            Verdict::NotShown => "not shown",
        }
    }
}

/// One finding with our evidence.
#[derive(Clone, Debug, Serialize)]
pub struct Finding {
    /// The study's claim.
    pub claim: String,
    /// Whether our runs show it.
    pub verdict: Verdict,
    /// The numbers and the explanation (Markdown).
    pub evidence: String,
}

fn find<'a>(runs: &[RunView<'a>], v: Variant, c: f64) -> Option<RunView<'a>> {
    runs.iter()
        .copied()
        .find(|r| r.variant == v && (r.current_mps - c).abs() < 1e-9)
}

/// Energy saving of `v` relative to CO-MPC1 at current `c`, in percent (Eq. 35 with the
/// commanded thrust, as Table 7).
pub fn saving_percent(runs: &[RunView<'_>], v: Variant, c: f64) -> Option<f64> {
    let e = find(runs, v, c)?.metrics.energy_command_wh;
    let e0 = find(runs, Variant::CoMpc1, c)?.metrics.energy_command_wh;
    Some((1.0 - e / e0) * 100.0)
}

/// Position-MAE ratio of `v` to CO-MPC1 at current `c` (Eq. 37).
pub fn position_ratio(runs: &[RunView<'_>], v: Variant, c: f64) -> Option<f64> {
    Some(
        find(runs, v, c)?.metrics.position_mae_m
            / find(runs, Variant::CoMpc1, c)?.metrics.position_mae_m,
    )
}

fn currents(runs: &[RunView<'_>]) -> Vec<f64> {
    let mut c: Vec<f64> = runs.iter().map(|r| r.current_mps).collect();
    c.sort_by(|a, b| a.total_cmp(b));
    c.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    c
}

fn list(values: impl Iterator<Item = String>) -> String {
    values.collect::<Vec<_>>().join(", ")
}

/// Check the study's findings against the runs. `hold_power_w` is the thruster power that
/// holds the vehicle's net buoyancy at rest (from the allocation), for the explanation.
pub fn findings(runs: &[RunView<'_>], hold_power_w: f64) -> Vec<Finding> {
    let cs = currents(runs);
    let mut out = Vec::new();

    // 1. EO-MPC1 saves 3–21 % at equal or better tracking.
    {
        let s: Vec<(f64, f64, f64)> = cs
            .iter()
            .filter_map(|&c| {
                Some((
                    c,
                    saving_percent(runs, Variant::EoMpc1, c)?,
                    position_ratio(runs, Variant::EoMpc1, c)?,
                ))
            })
            .collect();
        let saves = s
            .iter()
            .filter(|(_, sv, r)| *sv >= 3.0 && *r <= 1.01)
            .count();
        let verdict = if !s.is_empty() && saves == s.len() {
            Verdict::Shown
        } else if saves > 0 {
            Verdict::Partly
        } else {
            Verdict::NotShown
        };
        let max_p = runs
            .iter()
            .filter(|r| r.variant == Variant::CoMpc1)
            .map(|r| r.metrics.planned_power_max_w)
            .fold(0.0, f64::max);
        out.push(Finding {
            claim: "EO-MPC1 saves 3.1–21.4 % energy over CO-MPC1 at equal or better tracking (Table 7, Table 3).".into(),
            verdict,
            evidence: format!(
                "Our EO-MPC1 saving against CO-MPC1: {}; its position-MAE ratio (Eq. 37): {}. \
                 With the paper's weights the tracking term eᵀQe (Q = 4.95·10⁶ on position) is 10³–10⁴ times \
                 γ₁ p(f_T, ν) (γ₁ = 2, |p| of a few hundred W), so the power term barely moves the optimum; \
                 EO-MPC1 can only differ where its ±500 W constraint binds, and CO-MPC1's own plans reach at most \
                 {max_p:.0} W of |p| here. The paper's larger savings therefore cannot come from these cost terms \
                 at these weights (SPEC §6a found the same with acados); they would need a path or plant on which \
                 |p| is pushed well beyond 500 W for long stretches.",
                list(s.iter().map(|(c, sv, _)| format!("{sv:+.2} % at {c} m/s"))),
                list(s.iter().map(|(c, _, r)| format!("{r:.3} at {c} m/s"))),
            ),
        });
    }

    // 2. EO-MPC2/3 save more but drift (worse tracking), more in strong current.
    {
        let mut lines = Vec::new();
        let mut more = 0;
        let mut worse = 0;
        let mut n = 0;
        for &c in &cs {
            for v in [Variant::EoMpc2, Variant::EoMpc3] {
                if let (Some(sv), Some(r), Some(s1)) = (
                    saving_percent(runs, v, c),
                    position_ratio(runs, v, c),
                    saving_percent(runs, Variant::EoMpc1, c),
                ) {
                    n += 1;
                    more += usize::from(sv > s1);
                    worse += usize::from(r > 1.05);
                    lines.push(format!(
                        "{} at {c} m/s: saving {sv:+.2} %, position-MAE ratio {r:.2}",
                        v.name()
                    ));
                }
            }
        }
        let verdict = if n > 0 && more == n && worse == n {
            Verdict::Shown
        } else if more + worse > 0 {
            Verdict::Partly
        } else {
            Verdict::NotShown
        };
        out.push(Finding {
            claim: "EO-MPC2 and EO-MPC3 save more energy than EO-MPC1 but track worse (position MAE about twice CO-MPC1's), \
                    the more so in strong current."
                .into(),
            verdict,
            evidence: format!(
                "{}. The thrust-rate term Δf_Tᵀ R_δ Δf_T with f_T(−1) = 0 (the paper's Algorithm 1) also penalises the \
                 thrust applied at k = 0, so these controllers under-thrust against the steady loads (net buoyancy, \
                 drag, current) and trail the reference: less energy for more error.",
                lines.join("; ")
            ),
        });
    }

    // 3. Savings shrink as the current grows.
    {
        let mut lines = Vec::new();
        let mut decreasing = 0;
        let mut n = 0;
        for v in [Variant::EoMpc1, Variant::EoMpc2, Variant::EoMpc3] {
            let s: Vec<f64> = cs
                .iter()
                .filter_map(|&c| saving_percent(runs, v, c))
                .collect();
            if s.len() == cs.len() && s.len() >= 2 {
                n += 1;
                if s.windows(2).all(|w| w[1] <= w[0] + 1e-9) {
                    decreasing += 1;
                }
                lines.push(format!(
                    "{}: {}",
                    v.name(),
                    list(s.iter().map(|x| format!("{x:+.2} %")))
                ));
            }
        }
        let verdict = if n > 0 && decreasing == n {
            Verdict::Shown
        } else if decreasing > 0 {
            Verdict::Partly
        } else {
            Verdict::NotShown
        };
        out.push(Finding {
            claim: "The energy saving shrinks as the current grows (Fig. 17).".into(),
            verdict,
            evidence: format!(
                "Savings relative to CO-MPC1 at {} m/s: {}. In strong current most of the energy goes into holding \
                 station against the flow, which every variant must pay, so relative savings fall.",
                list(cs.iter().map(|c| format!("{c}"))),
                lines.join("; ")
            ),
        });
    }

    // 4. Peak power ≈ 14 kW.
    {
        let peaks: Vec<(Variant, f64, f64)> = runs
            .iter()
            .map(|r| (r.variant, r.current_mps, r.metrics.peak_power_w))
            .collect();
        let max = peaks.iter().map(|p| p.2).fold(0.0, f64::max);
        let verdict = if (max - 14_000.0).abs() < 3_000.0 {
            Verdict::Shown
        } else if max > 7_000.0 {
            Verdict::Partly
        } else {
            Verdict::NotShown
        };
        out.push(Finding {
            claim: "The instantaneous thruster power peaks at about 14 kW in the turns and slopes (Figs. 14–16).".into(),
            verdict,
            evidence: format!(
                "Our largest instantaneous power is {max:.0} W (per run: {}). The ±800 N bound caps one thruster at \
                 about {:.1} kW (Eq. 34), six at {:.1} kW; how close a run comes depends on how sharp the path's turns \
                 and slopes are, and our path is a reconstruction (the paper's 88 waypoints are not public).",
                list(peaks.iter().map(|(v, c, p)| format!("{} {c} m/s {p:.0} W", v.name()))),
                0.0224 * 800.0 * (800.0f64 / 0.0268).sqrt() / 1000.0,
                6.0 * 0.0224 * 800.0 * (800.0f64 / 0.0268).sqrt() / 1000.0,
            ),
        });
    }

    // 5. The power constraint binds in the energy-demanding parts.
    {
        let mut lines = Vec::new();
        let mut active = 0;
        let mut n = 0;
        for r in runs
            .iter()
            .filter(|r| matches!(r.variant, Variant::EoMpc1 | Variant::EoMpc3))
        {
            n += 1;
            let f = r.metrics.power_constraint_active_fraction;
            if f > 0.0 {
                active += 1;
            }
            // Where: the reference's yaw rate and vertical speed when the bound binds.
            let binding: Vec<&LogRow> = r
                .rows
                .iter()
                .filter(|x| x.planned_power_max_w >= 499.0)
                .collect();
            let turning = binding
                .iter()
                .filter(|x| x.reference[11].abs() > 0.05 || x.reference[8].abs() > 0.02)
                .count();
            lines.push(format!(
                "{} at {} m/s: active in {:.1} % of the steps{}",
                r.variant.name(),
                r.current_mps,
                100.0 * f,
                if binding.is_empty() {
                    String::new()
                } else {
                    format!(
                        ", {:.0} % of them in turns or slopes",
                        100.0 * turning as f64 / binding.len() as f64
                    )
                }
            ));
        }
        let verdict = if n > 0 && active == n {
            Verdict::Shown
        } else if active > 0 {
            Verdict::Partly
        } else {
            Verdict::NotShown
        };
        out.push(Finding {
            claim: "The ±500 W system-power constraint is active in the energy-demanding turns (Fig. 18).".into(),
            verdict,
            evidence: format!(
                "{}. (Active: some stage of the plan within 1 W of the bound; a turn or slope: reference yaw rate \
                 above 0.05 rad/s or vertical speed above 0.02 m/s.)",
                lines.join("; ")
            ),
        });
    }

    // Context for every energy comparison: the cost of holding the net buoyancy.
    out.push(Finding {
        claim: "(Context, not a claim of the paper.) Every variant pays for holding the vehicle's net buoyancy.".into(),
        verdict: Verdict::Shown,
        evidence: format!(
            "The thrusters that hold the ≈270 N of net buoyancy at rest draw {hold_power_w:.0} W (the unique \
             allocation f = B_T⁻¹τ, Eq. 34), i.e. {:.1} Wh over a 7-minute run — a floor no cost term can remove.",
            hold_power_w * 420.0 / 3600.0
        ),
    });
    out
}

/// Thruster power (W) that holds the net buoyancy B − W at rest, level: the unique allocation
/// f = B_T⁻¹ [0, 0, −(B − W), 0, 0, 0] (B_T is square) and Eq. 34. None if B_T is singular.
pub fn hold_power(params: &uuv::VehicleParams) -> Option<f64> {
    let model = uuv::Model::controller(params).ok()?;
    let inv = model.allocation().try_inverse()?;
    let (weight, buoyancy) = model.weight_and_buoyancy();
    let tau = nalgebra::Vector6::new(0.0, 0.0, -(buoyancy - weight), 0.0, 0.0, 0.0);
    let f = inv * tau;
    let f: [f64; 6] = core::array::from_fn(|i| f[i]);
    Some(uuv::power::total_power(model.power(), &f))
}

/// The findings as Markdown.
pub fn to_markdown(findings: &[Finding]) -> String {
    let mut s = String::new();
    for (i, f) in findings.iter().enumerate() {
        s.push_str(&format!(
            "{}. **{}** — *{}*. {}\n\n",
            i + 1,
            f.claim,
            f.verdict.label(),
            f.evidence
        ));
    }
    s
}
