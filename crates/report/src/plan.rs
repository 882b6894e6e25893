//! The figures of a whole-mission plan (`eompc plan --out`): its speed over ground along the
//! path against the cap, its electrical power over time, and the plan from above over the
//! path and the pen.

use mpc::inspection::Plan;
use trajectory::site::NetPen;
use trajectory::vec3::Vec3;

use crate::draw::line_chart::{LineChart, Series};
use crate::draw::palette;
use crate::draw::trajectory_figures::{TopView, Track, TrajectoryDrawing};

/// Speed over ground (m/s) against the progress σ, with the cap as a second series.
pub fn speed_along_path(plan: &Plan, cap_mps: f64, note: &str) -> LineChart {
    let speed: Vec<(f64, f64)> = plan
        .sigma
        .iter()
        .zip(&plan.states)
        .map(|(s, x)| (*s, (x[6] * x[6] + x[7] * x[7] + x[8] * x[8]).sqrt()))
        .collect();
    let end = plan.sigma.last().copied().unwrap_or(0.0);
    LineChart {
        title: "Plan: speed over ground along the path".into(),
        note: note.into(),
        x_label: "progress along the path σ [m]".into(),
        y_label: "speed over ground [m/s]".into(),
        series: vec![
            Series {
                name: "plan".into(),
                points: speed,
            },
            Series {
                name: format!("limit {cap_mps} m/s"),
                points: vec![(0.0, cap_mps), (end, cap_mps)],
            },
        ],
    }
}

/// The thrusters' electrical power (Eq. 34 per thruster, W) over time.
pub fn power(plan: &Plan, note: &str) -> LineChart {
    LineChart {
        title: "Plan: thrusters' electrical power".into(),
        note: note.into(),
        x_label: "time [s]".into(),
        y_label: "Σ_j P_j [W]".into(),
        series: vec![Series {
            name: "plan".into(),
            points: plan
                .t
                .iter()
                .zip(&plan.power_w)
                .map(|(t, p)| (*t, *p))
                .collect(),
        }],
    }
}

/// The plan's positions from above over `path` (the inspection path's points) and `pen`.
pub fn top_view(plan: &Plan, path: Vec<Vec3>, pen: &NetPen, note: &str) -> TopView {
    let track = Track {
        label: "plan".into(),
        color: palette::series(1),
        dashed: false,
        points: plan.states.iter().map(|x| [x[0], x[1], x[2]]).collect(),
    };
    let mut drawing = TrajectoryDrawing::tracking("Plan from above", note, path, vec![track], pen);
    drawing.path_label = "inspection path".into();
    TopView(drawing)
}
