//! The reference as a CSV table: time, the 12 states and the world velocity.

use crate::error::ReportError;
use std::fmt::Write as _;
use std::path::Path;
use trajectory::Reference;

/// The CSV header: t, η, ν, η̇₁.
pub const HEADER: &str = "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,vx,vy,vz";

/// The table as text, one row per reference.
pub fn to_csv(references: &[Reference]) -> String {
    let mut out = String::with_capacity(references.len() * 200);
    out.push_str(HEADER);
    out.push('\n');
    for r in references {
        // Shortest round-trip form, exponent for tiny values, no negative zero.
        let _ = write!(out, "{:?}", r.t + 0.0);
        for value in r.state.iter().chain(&r.world_velocity) {
            let _ = write!(out, ",{:?}", value + 0.0);
        }
        out.push('\n');
    }
    out
}

/// Write the table to `path`.
pub fn write(path: &Path, references: &[Reference]) -> Result<(), ReportError> {
    std::fs::write(path, to_csv(references)).map_err(|e| ReportError {
        file: path.display().to_string(),
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_row_per_reference_with_every_column() {
        let r = Reference::from_motion(
            1.5,
            [1.0, 2.0, -3.0],
            0.5,
            [0.1, 0.2, -0.05],
            0.01,
            [0.0; 3],
            0.2,
        );
        let text = to_csv(&[r, r]);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        assert_eq!(lines[0].split(',').count(), 16);
        let row: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
        assert_eq!(row.len(), 16);
        assert_eq!(&row[..7], &[1.5, 1.0, 2.0, -3.0, 0.0, 0.0, 0.5]);
        assert_eq!(&row[7..13], &r.twist());
        assert_eq!(&row[13..], &[0.1, 0.2, -0.05]);
    }
}
