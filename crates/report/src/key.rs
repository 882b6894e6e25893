//! A key drawn beside a chart rather than over it: one row per entry, a symbol and its text.

use crate::error::DrawError;
use crate::style;
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// How an entry is drawn in the key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Symbol {
    /// A solid line.
    Line(RGBColor, u32),
    /// A dashed line.
    Dashed(RGBColor, u32),
    /// A filled dot of radius (px).
    Dot(RGBColor, u32),
    /// An open ring of radius (px).
    Ring(RGBColor, u32),
    /// A filled triangle pointing right.
    Arrow(RGBColor),
    /// A numbered marker, as [`draw_numbered`] draws on the chart.
    Number(usize),
    /// No symbol: a note.
    Blank,
}

/// One row of a key.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyEntry {
    /// The symbol.
    pub symbol: Symbol,
    /// Its text.
    pub text: String,
}

impl KeyEntry {
    /// An entry.
    pub fn new(symbol: Symbol, text: impl Into<String>) -> Self {
        KeyEntry {
            symbol,
            text: text.into(),
        }
    }
}

const ROW_PX: i32 = 27;
const SYMBOL_PX: i32 = 30;

/// Draw `entries` from the top of `area` down; returns the height used, pixels.
pub fn draw_key<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[KeyEntry],
) -> Result<i32, DrawError> {
    let x = 8;
    let mut y = style::MARGIN_PX as i32 + ROW_PX / 2;
    let text_style = style::black(style::LEGEND_PX).pos(Pos::new(HPos::Left, VPos::Center));
    for entry in entries {
        draw_symbol(area, entry.symbol, (x + SYMBOL_PX / 2, y))?;
        area.draw(&Text::new(
            entry.text.clone(),
            (x + SYMBOL_PX + 8, y),
            text_style.clone(),
        ))?;
        y += ROW_PX;
    }
    Ok(y)
}

fn draw_symbol<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    symbol: Symbol,
    (cx, cy): (i32, i32),
) -> Result<(), DrawError> {
    let half = SYMBOL_PX / 2 - 2;
    match symbol {
        Symbol::Line(color, width) => area.draw(&PathElement::new(
            vec![(cx - half, cy), (cx + half, cy)],
            color.stroke_width(width),
        ))?,
        Symbol::Dashed(color, width) => {
            for dx in [-half, -half / 3 + 2] {
                area.draw(&PathElement::new(
                    vec![(cx + dx, cy), (cx + dx + 8, cy)],
                    color.stroke_width(width),
                ))?;
            }
            area.draw(&PathElement::new(
                vec![(cx + half - 6, cy), (cx + half, cy)],
                color.stroke_width(width),
            ))?;
        }
        Symbol::Dot(color, r) => area.draw(&Circle::new((cx, cy), r, color.filled()))?,
        Symbol::Ring(color, r) => area.draw(&Circle::new((cx, cy), r, color.stroke_width(3)))?,
        Symbol::Arrow(color) => area.draw(&Polygon::new(
            vec![(cx + 7, cy), (cx - 5, cy - 6), (cx - 5, cy + 6)],
            color.filled(),
        ))?,
        Symbol::Number(n) => draw_numbered(area, n, (cx, cy))?,
        Symbol::Blank => {}
    }
    Ok(())
}

/// Draw a white disc with a black ring and the number `n` in it, centred on `at`.
pub fn draw_numbered<DB, CT>(
    area: &DrawingArea<DB, CT>,
    n: usize,
    at: CT::From,
) -> Result<(), DrawError>
where
    DB: DrawingBackend,
    CT: CoordTranslate,
{
    let centred = style::black(style::TICK_PX).pos(Pos::new(HPos::Center, VPos::Center));
    let marker = EmptyElement::at(at)
        + Circle::new((0, 0), 11, WHITE.filled())
        + Circle::new((0, 0), 11, BLACK.stroke_width(1))
        + Text::new(n.to_string(), (0, 1), centred);
    area.draw(&marker)?;
    Ok(())
}
