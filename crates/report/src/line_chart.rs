//! Line charts of several named series against one x axis (error norms, power, energy, …).

use crate::error::DrawError;
use crate::figure::{header, legend, Figure};
use crate::palette;
use crate::style;
use plotters::coord::Shift;
use plotters::prelude::*;

/// One named series of (x, y) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Points in x order.
    pub points: Vec<(f64, f64)>,
}

/// A chart with a title, axes with units and a legend; series take the palette in order.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title.
    pub title: String,
    /// Note under the title (may be empty).
    pub note: String,
    /// x axis description with unit, e.g. "time [s]".
    pub x_label: String,
    /// y axis description with unit, e.g. "‖e_η₁‖ [m]".
    pub y_label: String,
    /// The series.
    pub series: Vec<Series>,
}

/// The range of `values` with 5 % padding; a unit range around a single value.
pub fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * lo.abs().max(1.0) {
        return (lo - 0.5, hi + 0.5);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

impl Figure for LineChart {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), DrawError> {
        let body = header(area, &self.title, &self.note)?;
        let all = || self.series.iter().flat_map(|s| s.points.iter());
        let (x0, x1) = padded_range(all().map(|p| p.0));
        let (y0, y1) = padded_range(all().map(|p| p.1));
        let mut chart = ChartBuilder::on(&body)
            .margin(style::MARGIN_PX)
            .x_label_area_size(55)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .axis_desc_style(style::black(style::AXIS_PX))
            .label_style(style::black(style::TICK_PX))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (i, series) in self.series.iter().enumerate() {
            let color = palette::series(i);
            chart
                .draw_series(LineSeries::new(
                    series.points.iter().copied(),
                    color.stroke_width(style::LINE_WIDTH),
                ))?
                .label(series.name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
        }
        if !self.series.is_empty() {
            legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        }
        Ok(())
    }
}
