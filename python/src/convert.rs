//! Values across the boundary: fixed-length vectors in (any float sequence), numpy arrays out,
//! serde values (metrics, diagnostics, summaries) as Python dicts and lists, Python values as
//! the JSON of a case and the TOML literal of an override.

use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyList, PyString, PyTuple};

/// A 1-D float argument: a numpy array, a list or a tuple (converted to float64).
pub type Vector<'py> = PyArrayLike1<'py, f64, AllowTypeChange>;

/// `value` as exactly `N` numbers; the error names the argument and what it should hold.
pub fn fixed<const N: usize>(value: &Vector<'_>, what: &str) -> PyResult<[f64; N]> {
    let view = value.as_array();
    if view.len() != N {
        return Err(crate::error::message(format!(
            "{what} must have {N} elements, got {}",
            view.len()
        )));
    }
    Ok(core::array::from_fn(|i| view[i]))
}

/// A 1-D float64 array.
pub fn vector<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// Rows of `N` numbers as an (n, N) float64 array.
pub fn rows<'py, const N: usize>(py: Python<'py>, rows: &[[f64; N]]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat)
        .reshape([rows.len(), N])
        .expect("n·N elements reshape to (n, N)")
}

/// A nalgebra matrix as an (R, C) float64 array, row-major.
pub fn matrix<'py, const R: usize, const C: usize>(
    py: Python<'py>,
    m: &nalgebra::SMatrix<f64, R, C>,
) -> Bound<'py, PyArray2<f64>> {
    let rows_of: Vec<[f64; C]> = (0..R)
        .map(|r| core::array::from_fn(|c| m[(r, c)]))
        .collect();
    rows(py, &rows_of)
}

/// A serde value (what the CLI prints as JSON) as Python: dicts, lists, floats, ints, strings,
/// `None` (JSON's null, also a NaN, as in the CLI's JSON).
pub fn to_python<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            _ => PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any(),
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_python(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, to_python(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// Anything serde serialises, as [`to_python`] gives it.
pub fn serialize<'py, T: serde::Serialize>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let v = serde_json::to_value(value).map_err(crate::error::message)?;
    to_python(py, &v)
}

/// A Python value as JSON: None, bools, ints, floats, strings, sequences (numpy arrays through
/// `tolist()`) and dicts with string keys.
pub fn to_json(obj: &Bound<'_, PyAny>) -> PyResult<serde_json::Value> {
    use serde_json::Value;
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.extract::<String>()?));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = serde_json::Map::new();
        for (k, v) in d.iter() {
            map.insert(k.extract::<String>()?, to_json(&v)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = obj.extract()?;
        return items
            .iter()
            .map(to_json)
            .collect::<PyResult<Vec<_>>>()
            .map(Value::Array);
    }
    if !obj.is_instance_of::<PyFloat>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(Value::from(i)); // int, numpy integers
        }
        if obj.hasattr("tolist")? {
            return to_json(&obj.call_method0("tolist")?); // numpy arrays
        }
    }
    let x: f64 = obj.extract()?;
    Ok(serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number))
}

/// A Python value as the TOML literal of `--set key=VALUE`: true/false, numbers exactly (a
/// float prints so that it parses back to the same bits), quoted strings, arrays.
pub fn toml_literal(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(b.is_true().to_string());
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(serde_json::Value::String(s.extract::<String>()?).to_string());
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = obj.extract()?;
        let parts = items
            .iter()
            .map(toml_literal)
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(format!("[{}]", parts.join(", ")));
    }
    if !obj.is_instance_of::<PyFloat>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(i.to_string()); // int, numpy integers
        }
    }
    let x: f64 = obj.extract()?;
    Ok(number(x))
}

/// `x` as text that parses back to the same bits (TOML's and the CLI's `inf`/`nan` for those).
pub fn number(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        format!("{x:?}")
    }
}

/// `--set key=VALUE` arguments from a dict of dotted keys to values.
pub fn overrides(dict: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<String>> {
    let Some(dict) = dict else {
        return Ok(Vec::new());
    };
    dict.iter()
        .map(|(k, v)| Ok(format!("{}={}", k.extract::<String>()?, toml_literal(&v)?)))
        .collect()
}
