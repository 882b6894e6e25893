//! The inspection site: the net pen's geometry and the clearance the vehicle keeps from it.
//! The default is `configs/sites/blue-endeavour.toml`, embedded; any other file may replace it.

use crate::error::{describe_toml_error, SiteError};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The embedded Blue Endeavour site file.
pub const BLUE_ENDEAVOUR_TOML: &str = include_str!("../../../configs/sites/blue-endeavour.toml");

/// A site: its name and its net pen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Site {
    /// Human-readable name.
    pub name: String,
    /// The pen the vehicle inspects.
    pub net_pen: NetPen,
}

/// A cylindrical net pen hanging from the surface (z = 0) down to `−depth_m`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetPen {
    /// World (x, y) of the pen's axis, m.
    pub centre: [f64; 2],
    /// Internal diameter, m.
    pub internal_diameter_m: f64,
    /// Depth of the net below the surface, m.
    pub depth_m: f64,
    /// Mesh size, m.
    pub mesh_size_m: f64,
    /// Horizontal distance the reference keeps outside the net, m.
    pub clearance_m: f64,
}

impl NetPen {
    /// Net radius, m.
    pub fn radius(&self) -> f64 {
        self.internal_diameter_m / 2.0
    }

    /// Radius the reference must stay outside: net radius + clearance, m.
    pub fn keep_out_radius(&self) -> f64 {
        self.radius() + self.clearance_m
    }

    /// Horizontal distance of (x, y) from the pen's axis, m.
    pub fn distance_from_axis(&self, x: f64, y: f64) -> f64 {
        (x - self.centre[0]).hypot(y - self.centre[1])
    }
}

impl Site {
    /// The embedded Blue Endeavour site (paper Table 1).
    pub fn blue_endeavour() -> Result<Site, SiteError> {
        Site::parse(BLUE_ENDEAVOUR_TOML, "configs/sites/blue-endeavour.toml")
    }

    /// Read a site TOML file.
    pub fn from_path(path: &Path) -> Result<Site, SiteError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| SiteError {
            file: file.clone(),
            message: format!("cannot read: {e}"),
        })?;
        Site::parse(&text, &file)
    }

    /// Parse site TOML; `file` names the source in errors.
    pub fn parse(text: &str, file: &str) -> Result<Site, SiteError> {
        let bad = |message: String| SiteError {
            file: file.to_string(),
            message,
        };
        let site: Site = toml::from_str(text).map_err(|e| bad(describe_toml_error(text, &e)))?;
        let pen = &site.net_pen;
        let positive = [
            ("net_pen.internal_diameter_m", pen.internal_diameter_m),
            ("net_pen.depth_m", pen.depth_m),
            ("net_pen.mesh_size_m", pen.mesh_size_m),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(bad(format!(
                    "{field}: must be a positive number of metres, got {value}"
                )));
            }
        }
        if !(pen.clearance_m.is_finite() && pen.clearance_m >= 0.0) {
            return Err(bad(format!(
                "net_pen.clearance_m: must be a number of metres ≥ 0, got {}",
                pen.clearance_m
            )));
        }
        if pen.centre.iter().any(|c| !c.is_finite()) {
            return Err(bad(format!(
                "net_pen.centre: must be finite, got {:?}",
                pen.centre
            )));
        }
        Ok(site)
    }
}
