//! The reference trajectory seen from above (with the net and its clearance circle) and in 3-D
//! (with the net wall), as in the paper's Figs. 8–9. A key beside the chart explains every
//! symbol and numbers the landmarks of the route.

mod top_view;
mod view_3d;

pub use top_view::TopView;
pub use view_3d::View3d;

use crate::error::DrawError;
use crate::key::{draw_numbered, KeyEntry, Symbol};
use crate::palette;
use crate::style;
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use trajectory::presets::Landmark;
use trajectory::site::NetPen;
use trajectory::vec3::{distance, Vec3};
use trajectory::Trajectory;

/// Time step at which the path is sampled for drawing, s.
const SAMPLE_S: f64 = 0.25;
/// Width of the key beside the chart, pixels.
const KEY_WIDTH_PX: u32 = 430;

/// What both trajectory figures show.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryDrawing {
    /// Title.
    pub title: String,
    /// Note under the title, e.g. that the path is our reconstruction.
    pub note: String,
    /// Key text of the path, e.g. "reconstructed trajectory".
    pub path_label: String,
    /// Reference positions in time order, m.
    pub path: Vec<Vec3>,
    /// The waypoints, m.
    pub waypoints: Vec<Vec3>,
    /// Numbered places on the route, explained in the key.
    pub landmarks: Vec<Landmark>,
    /// The net pen.
    pub pen: NetPen,
}

impl TrajectoryDrawing {
    /// Sample `trajectory` for drawing next to `pen`.
    pub fn new(
        trajectory: &Trajectory,
        pen: &NetPen,
        title: &str,
        note: &str,
        path_label: &str,
    ) -> Self {
        TrajectoryDrawing {
            title: title.into(),
            note: note.into(),
            path_label: path_label.into(),
            path: trajectory
                .sample(SAMPLE_S)
                .iter()
                .map(|r| r.position())
                .collect(),
            waypoints: trajectory.waypoints().points(),
            landmarks: vec![],
            pen: *pen,
        }
    }

    /// The same drawing with numbered landmarks, each moved onto the nearest sampled point
    /// of the path.
    pub fn with_landmarks(mut self, landmarks: Vec<Landmark>) -> Self {
        let nearest = |at: Vec3| {
            self.path
                .iter()
                .copied()
                .min_by(|a, b| distance(*a, at).total_cmp(&distance(*b, at)))
                .unwrap_or(at)
        };
        self.landmarks = landmarks
            .into_iter()
            .map(|l| Landmark {
                at: nearest(l.at),
                ..l
            })
            .collect();
        self
    }

    fn start(&self) -> Vec3 {
        self.path.first().copied().unwrap_or([0.0; 3])
    }

    fn end(&self) -> Vec3 {
        self.path.last().copied().unwrap_or([0.0; 3])
    }

    /// Key rows for the path, its ends and the landmarks.
    fn path_key(&self) -> Vec<KeyEntry> {
        let mut rows = vec![
            KeyEntry::new(
                Symbol::Line(palette::series(0), 3),
                self.path_label.as_str(),
            ),
            KeyEntry::new(
                Symbol::Ring(palette::START, 7),
                format!("start {}", show(self.start())),
            ),
            KeyEntry::new(
                Symbol::Dot(palette::END, 5),
                format!("end {}", show(self.end())),
            ),
        ];
        for (i, landmark) in self.landmarks.iter().enumerate() {
            rows.push(KeyEntry::new(
                Symbol::Number(i + 1),
                landmark.label.as_str(),
            ));
        }
        rows
    }
}

fn show(p: Vec3) -> String {
    format!("[{:.2}, {:.2}, {:.2}] m", p[0], p[1], p[2])
}

/// Split a figure body into the chart (left) and the key (right).
fn chart_and_key<DB: DrawingBackend>(
    body: &DrawingArea<DB, Shift>,
) -> (DrawingArea<DB, Shift>, DrawingArea<DB, Shift>) {
    body.split_horizontally(body.dim_in_pixel().0.saturating_sub(KEY_WIDTH_PX))
}

/// The path line, the start (open green circle), the end (red dot) and the numbered
/// landmarks; `at` maps a world point to the chart's coordinates.
fn draw_path<DB, CT>(
    area: &DrawingArea<DB, CT>,
    d: &TrajectoryDrawing,
    at: impl Fn(Vec3) -> CT::From,
) -> Result<(), DrawError>
where
    DB: DrawingBackend,
    CT: CoordTranslate,
    CT::From: Clone,
{
    let line = palette::series(0).stroke_width(style::LINE_WIDTH);
    area.draw(&PathElement::new(
        d.path.iter().map(|&p| at(p)).collect::<Vec<_>>(),
        line,
    ))?;
    area.draw(&Circle::new(
        at(d.start()),
        10,
        palette::START.stroke_width(3),
    ))?;
    area.draw(&Circle::new(at(d.end()), 5, palette::END.filled()))?;
    for (i, landmark) in d.landmarks.iter().enumerate() {
        draw_numbered(area, i + 1, at(landmark.at))?;
    }
    Ok(())
}
