//! Waypoint files: UUV Simulator's YAML (`uuv_control_utils/config/example_waypoints.yaml`)
//! and the same structure in TOML. Both are read through one generic value tree, so
//! both give the same errors, naming the file, the waypoint index and the field.

use crate::error::{describe_toml_error, WaypointError, WaypointProblem};
use crate::waypoint::{Frame, Waypoint, WaypointSet};
use std::fmt::Write as _;
use std::path::Path;
use yaml_serde::{Mapping, Value};

/// The syntax of a waypoint file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileFormat {
    /// YAML, UUV Simulator's format (`.yaml`, `.yml`).
    Yaml,
    /// TOML with the same keys (`.toml`).
    Toml,
}

impl FileFormat {
    /// The format a file name's extension stands for.
    pub fn from_path(path: &Path) -> Option<FileFormat> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "yaml" | "yml" => Some(FileFormat::Yaml),
            "toml" => Some(FileFormat::Toml),
            _ => None,
        }
    }
}

const WAYPOINT_FIELDS: [&str; 4] = ["point", "max_forward_speed", "heading", "use_fixed_heading"];
const TOP_LEVEL_KEYS: [&str; 2] = ["inertial_frame_id", "waypoints"];

impl WaypointSet {
    /// Read a waypoint file; the format follows the extension.
    pub fn from_path(path: &Path) -> Result<WaypointSet, WaypointError> {
        let file = path.display().to_string();
        let format = FileFormat::from_path(path)
            .ok_or_else(|| WaypointError::new(&file, WaypointProblem::Format))?;
        let text = std::fs::read_to_string(path)
            .map_err(|e| WaypointError::new(&file, WaypointProblem::Read(e.to_string())))?;
        WaypointSet::parse(&text, format, &file)
    }

    /// Parse waypoint-file text; `file` names the source in errors.
    pub fn parse(text: &str, format: FileFormat, file: &str) -> Result<WaypointSet, WaypointError> {
        let syntax = |message: String| WaypointError::new(file, WaypointProblem::Syntax(message));
        let value: Value = match format {
            // The parser's place, where its message leaves it out; an error without one
            // (several documents, say) concerns the whole file.
            FileFormat::Yaml => yaml_serde::from_str(text).map_err(|e| {
                let message = e.to_string();
                syntax(match e.location() {
                    _ if message.contains(" line ") => message,
                    Some(at) => format!("line {}: {message}", at.line()),
                    None => format!("the file as a whole: {message}"),
                })
            })?,
            FileFormat::Toml => {
                toml::from_str(text).map_err(|e| syntax(describe_toml_error(text, &e)))?
            }
        };
        from_value(&value, file)
    }

    /// The set as UUV Simulator YAML, preceded by `header` as `#` comment lines.
    pub fn to_yaml(&self, header: &str) -> String {
        let mut out = comment_lines(header, "#");
        let _ = writeln!(out, "inertial_frame_id: {}", self.frame().name());
        out.push_str("waypoints:\n");
        for w in self.waypoints() {
            let [x, y, z] = w.point;
            let _ = writeln!(out, "- point: [{x:?}, {y:?}, {z:?}]");
            let _ = writeln!(out, "  max_forward_speed: {:?}", w.max_forward_speed);
            let _ = writeln!(out, "  heading: {:?}", w.heading);
            let _ = writeln!(out, "  use_fixed_heading: {}", w.use_fixed_heading);
        }
        out
    }

    /// The set as TOML with the same keys, preceded by `header` as `#` comment lines.
    pub fn to_toml(&self, header: &str) -> String {
        let mut out = comment_lines(header, "#");
        let _ = writeln!(out, "inertial_frame_id = \"{}\"", self.frame().name());
        for w in self.waypoints() {
            let [x, y, z] = w.point;
            out.push_str("\n[[waypoints]]\n");
            let _ = writeln!(out, "point = [{x:?}, {y:?}, {z:?}]");
            let _ = writeln!(out, "max_forward_speed = {:?}", w.max_forward_speed);
            let _ = writeln!(out, "heading = {:?}", w.heading);
            let _ = writeln!(out, "use_fixed_heading = {}", w.use_fixed_heading);
        }
        out
    }
}

fn comment_lines(text: &str, mark: &str) -> String {
    text.lines()
        .map(|l| format!("{mark} {l}").trim_end().to_string() + "\n")
        .collect()
}

fn layout(file: &str, message: String) -> WaypointError {
    WaypointError::new(file, WaypointProblem::Layout(message))
}

/// Walk the generic tree: a bare list, or a map with `inertial_frame_id` and `waypoints`.
fn from_value(value: &Value, file: &str) -> Result<WaypointSet, WaypointError> {
    let (frame, list) = match value {
        Value::Sequence(list) => (Frame::World, list),
        Value::Mapping(map) => top_level(map, file)?,
        _ => {
            return Err(layout(
                file,
                "expected a list of waypoints or a map with `waypoints`".into(),
            ))
        }
    };
    let mut set = WaypointSet::new(frame);
    for (index, item) in list.iter().enumerate() {
        set.push(waypoint(item, file, index)?)
            .map_err(|e| WaypointError::new(file, e.problem))?;
    }
    Ok(set)
}

fn top_level<'a>(map: &'a Mapping, file: &str) -> Result<(Frame, &'a Vec<Value>), WaypointError> {
    for key in map.keys() {
        let name = key.as_str().unwrap_or("?");
        if !TOP_LEVEL_KEYS.contains(&name) {
            return Err(layout(
                file,
                format!("unknown top-level key `{name}` (known: inertial_frame_id, waypoints)"),
            ));
        }
    }
    let frame = match map.get("inertial_frame_id") {
        None => Frame::World,
        Some(v) => {
            let name = v.as_str().unwrap_or("");
            Frame::from_name(name).ok_or_else(|| {
                layout(
                    file,
                    format!(
                        "inertial_frame_id: expected \"world\" or \"world_ned\", got {}",
                        show(v)
                    ),
                )
            })?
        }
    };
    match map.get("waypoints") {
        Some(Value::Sequence(list)) => Ok((frame, list)),
        Some(other) => Err(layout(
            file,
            format!("waypoints: expected a list, got {}", show(other)),
        )),
        None => Err(layout(file, "missing key `waypoints`".into())),
    }
}

fn waypoint(item: &Value, file: &str, index: usize) -> Result<Waypoint, WaypointError> {
    let bad = |field: &str, message: String| WaypointError::field(file, index, field, message);
    let Value::Mapping(map) = item else {
        return Err(WaypointError::new(
            file,
            WaypointProblem::Layout(format!(
                "waypoints[{index}]: expected a map with `point` and `max_forward_speed`, got {}",
                show(item)
            )),
        ));
    };
    for key in map.keys() {
        let name = key.as_str().unwrap_or("?");
        if !WAYPOINT_FIELDS.contains(&name) {
            return Err(bad(
                name,
                format!("unknown field (known: {})", WAYPOINT_FIELDS.join(", ")),
            ));
        }
    }
    let number = |field: &str, v: &Value| {
        v.as_f64()
            .ok_or_else(|| bad(field, format!("expected a number, got {}", show(v))))
    };
    let point = match map.get("point") {
        None => {
            return Err(bad(
                "point",
                "missing (expected [x, y, z] in metres)".into(),
            ))
        }
        Some(Value::Sequence(xyz)) if xyz.len() == 3 => [
            number("point", &xyz[0])?,
            number("point", &xyz[1])?,
            number("point", &xyz[2])?,
        ],
        Some(other) => {
            return Err(bad(
                "point",
                format!("expected [x, y, z] (three numbers), got {}", show(other)),
            ))
        }
    };
    let max_forward_speed = match map.get("max_forward_speed") {
        None => return Err(bad("max_forward_speed", "missing (m/s)".into())),
        Some(v) => number("max_forward_speed", v)?,
    };
    let heading = match map.get("heading") {
        None => 0.0,
        Some(v) => number("heading", v)?,
    };
    let use_fixed_heading = match map.get("use_fixed_heading") {
        None => false,
        Some(Value::Bool(b)) => *b,
        Some(other) => {
            return Err(bad(
                "use_fixed_heading",
                format!("expected true or false, got {}", show(other)),
            ))
        }
    };
    Ok(Waypoint {
        point,
        max_forward_speed,
        heading,
        use_fixed_heading,
    })
}

/// A short one-line rendering of a value for error messages.
fn show(v: &Value) -> String {
    let text = compact(v);
    if text.chars().count() > 60 {
        text.chars().take(57).collect::<String>() + "..."
    } else {
        text
    }
}

fn compact(v: &Value) -> String {
    match v {
        Value::Null => "nothing".into(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => format!("{s:?}"),
        Value::Sequence(items) => format!(
            "[{}]",
            items.iter().map(compact).collect::<Vec<_>>().join(", ")
        ),
        Value::Mapping(map) => format!(
            "{{{}}}",
            map.iter()
                .map(|(k, v)| format!("{}: {}", compact(k), compact(v)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Value::Tagged(tagged) => compact(&tagged.value),
    }
}
