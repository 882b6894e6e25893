//! TOML configurations overridden field by field from the command line (`--set a.b=value`):
//! parsing with errors that name the file, and the override of one dotted key.

use crate::config::ConfigError;

/// `text` as a TOML document; a syntax error gives its first line, naming `source`.
pub fn parse_toml(text: &str, source: &str) -> Result<toml::Value, ConfigError> {
    toml::from_str(text).map_err(|e| ConfigError {
        source: source.into(),
        field: None,
        message: e
            .to_string()
            .lines()
            .next()
            .unwrap_or("invalid TOML")
            .to_string(),
    })
}

/// Set `a.b.c = value` in a TOML document; the value is parsed as TOML (a bare word is a
/// string). Unknown paths are created and then rejected by the schema.
pub fn apply_override(doc: &mut toml::Value, spec: &str) -> Result<(), (Option<String>, String)> {
    let (path, raw) = spec
        .split_once('=')
        .ok_or((None, "expected key=value, e.g. solver.tol=1e-6".to_string()))?;
    let path = path.trim();
    if path.is_empty() {
        return Err((None, "empty key".into()));
    }
    let parsed: toml::Value = match toml::from_str::<toml::Table>(&format!("v = {}", raw.trim())) {
        Ok(t) => t
            .get("v")
            .cloned()
            .unwrap_or(toml::Value::String(raw.trim().into())),
        Err(_) => toml::Value::String(raw.trim().to_string()),
    };
    let mut node = doc;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        let table = node
            .as_table_mut()
            .ok_or((Some(parts[..i].join(".")), "is not a table".to_string()))?;
        if i + 1 == parts.len() {
            table.insert(part.to_string(), parsed);
            return Ok(());
        }
        node = table
            .entry(part.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    }
    Ok(())
}

/// A configuration of type `T` from `text` (named `source` in errors): parsed, the `--set`
/// `overrides` applied in order, deserialised (a wrong type names its field) and checked by
/// `validate` (which names the field it refuses).
pub fn load_with_overrides<T: serde::de::DeserializeOwned>(
    text: &str,
    source: &str,
    overrides: &[String],
    validate: impl Fn(&T) -> Result<(), (String, String)>,
) -> Result<T, ConfigError> {
    let error = |source: &str, field: Option<String>, message: String| ConfigError {
        source: source.into(),
        field,
        message,
    };
    let mut value = parse_toml(text, source)?;
    for o in overrides {
        apply_override(&mut value, o)
            .map_err(|(field, message)| error(&format!("override `{o}`"), field, message))?;
    }
    let cfg: T =
        crate::toml_fields::from_value(value).map_err(|e| error(source, e.field, e.message))?;
    validate(&cfg).map_err(|(field, message)| error(source, Some(field), message))?;
    Ok(cfg)
}
