//! `tools/foxglove/eompc-layout.json` shows only what eompc writes: every topic the layout
//! names (a key under `topics`, or the topic of a message path `/topic.field…`) is a topic of
//! a bag `eompc simulate --mcap` wrote, every frame it follows is one the bag has, and every
//! panel of the layout tree has its configuration.

use serde_json::Value;
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::Command;

fn layout() -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tools/foxglove/eompc-layout.json");
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).expect("the layout is JSON")
}

/// The topic of a Foxglove message path: up to the first `.`, `{` or `[` after the name.
fn topic_of(path: &str) -> &str {
    let end = path[1..]
        .find(['.', '{', '['])
        .map_or(path.len(), |i| i + 1);
    &path[..end]
}

/// Every topic the layout names.
fn layout_topics(v: &Value, under_topics: bool, out: &mut BTreeSet<String>) {
    match v {
        Value::String(s) if s.starts_with('/') => {
            out.insert(topic_of(s).to_string());
        }
        Value::Array(items) => items.iter().for_each(|i| layout_topics(i, false, out)),
        Value::Object(map) => {
            for (key, value) in map {
                if under_topics {
                    out.insert(key.clone());
                }
                layout_topics(value, key == "topics", out);
            }
        }
        _ => {}
    }
}

/// The panel ids in the layout tree.
fn panels(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::String(id) => out.push(id.clone()),
        Value::Object(map) => {
            for key in ["first", "second"] {
                panels(&map[key], out);
            }
        }
        _ => panic!("a layout node is a panel id or a split: {v}"),
    }
}

/// The topics of a bag `eompc simulate` writes for a controller's run.
fn written_topics() -> BTreeSet<String> {
    let dir = std::env::temp_dir().join(format!("eompc-foxglove-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let bag = dir.join("bag");
    let status = Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args(["simulate", "--controller", "eo-mpc1", "--duration", "0.4"])
        .arg("--mcap")
        .arg(&bag)
        .status()
        .expect("run eompc simulate");
    assert!(status.success());
    let yaml = std::fs::read_to_string(bag.join("metadata.yaml")).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    yaml.lines()
        .filter_map(|l| l.trim_start().strip_prefix("name: "))
        .map(|n| n.trim_matches('"').to_string())
        .collect()
}

#[test]
fn every_topic_of_the_layout_is_written_by_eompc() {
    let layout = layout();
    let mut named = BTreeSet::new();
    layout_topics(&layout["configById"], false, &mut named);
    // The panels the issue asks for: 3-D pose and path, thrust and power, the solver.
    for needed in [
        "/rexrov2/pose_gt",
        "/rexrov2/eompc/path",
        "/rexrov2/eompc/thrust",
        "/rexrov2/eompc/thruster_power",
        "/rexrov2/eompc/cycle",
        "/rexrov2/eompc/diagnostics",
    ] {
        assert!(
            named.contains(needed),
            "the layout shows {needed}: {named:?}"
        );
    }
    let written = written_topics();
    assert!(written.contains("/tf"), "{written:?}");
    let missing: Vec<_> = named.difference(&written).collect();
    assert!(
        missing.is_empty(),
        "the layout names topics eompc does not write: {missing:?}"
    );

    let frames = sim::record::RecorderOptions::default();
    let config = &layout["configById"];
    let follow = config["3D!eompc-vehicle"]["followTf"].as_str().unwrap();
    assert_eq!(follow, frames.body_frame);
    let mut ids = Vec::new();
    panels(&layout["layout"], &mut ids);
    assert_eq!(ids.len(), config.as_object().unwrap().len(), "{ids:?}");
    for id in &ids {
        assert!(config.get(id).is_some(), "panel {id} has no configuration");
    }
}

#[test]
fn message_paths_name_their_topic() {
    assert_eq!(
        topic_of("/rexrov2/eompc/thrust.data[0]"),
        "/rexrov2/eompc/thrust"
    );
    assert_eq!(topic_of("/a/b{x==1}.y"), "/a/b");
    assert_eq!(topic_of("/tf"), "/tf");
}
