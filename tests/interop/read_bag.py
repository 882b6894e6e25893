"""Open an eompc bag folder with `rosbags` (an independent pure-Python rosbag2 reader, not
the MCAP project's) with every warning an error, and check it against what eompc says it
wrote and against the run's log.csv:

- the topics, their types and message counts equal the expected manifest (JSON: topic ->
  [type, count]) and the counts in metadata.yaml equal the messages actually read;
- every message type's definition in the bag agrees with ROS 2 Jazzy's (rosbags' store
  refuses a definition that differs) and every message decodes;
- the stamps are the start time plus log.csv's t; poses, /tf, the reference path, thrust
  commands, thruster power, tracking errors and iterations equal log.csv's numbers exactly.

    python -W error read_bag.py BAG LOG_CSV MANIFEST_JSON START_NS

Prints a JSON summary; exits non-zero with the first mismatch.
"""

import csv
import json
import math
import sys
import warnings
from pathlib import Path

warnings.simplefilter("error")

from rosbags.rosbag2 import Reader  # noqa: E402
from rosbags.typesys import Stores, get_typestore, get_types_from_msg  # noqa: E402


def fail(message):
    sys.exit(f"read_bag.py: {message}")


def check(condition, message):
    if not condition:
        fail(message)


def log_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    steps = [r for r in rows if r["status"] != "end"]
    end = [r for r in rows if r["status"] == "end"]
    return steps, end


def num(row, key):
    text = row[key]
    return float(text) if text != "" else math.nan


def stamp_ns(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def main(bag, log_csv, manifest_json, start_ns):
    manifest = json.loads(Path(manifest_json).read_text())
    steps, end = log_rows(log_csv)
    check(len(end) == 1, "log.csv has no end row")
    times = [start_ns + round(num(r, "t") * 1e9) for r in steps]
    state_rows = steps + end

    store = get_typestore(Stores.ROS2_JAZZY)
    seen = {}
    with Reader(bag) as reader:
        topics = {c.topic: c for c in reader.connections}
        check(set(topics) == set(manifest),
              f"topics {sorted(topics)} != expected {sorted(manifest)}")
        for topic, (msgtype, count) in manifest.items():
            c = topics[topic]
            check(c.msgtype == msgtype, f"{topic}: type {c.msgtype} != {msgtype}")
            check(c.msgcount == count, f"{topic}: metadata count {c.msgcount} != {count}")
            # Registering the bag's definition fails if it differs from Jazzy's own.
            store.register(get_types_from_msg(c.msgdef.data, c.msgtype))
        check(reader.message_count == sum(n for _, n in manifest.values()),
              "metadata.yaml's message_count is not the sum of the topics'")
        check(reader.start_time == times[0], f"start {reader.start_time} != {times[0]}")
        for conn, timestamp, raw in reader.messages():
            msg = store.deserialize_cdr(raw, conn.msgtype)
            seen.setdefault(conn.topic, []).append((timestamp, msg))

    for topic, (_, count) in manifest.items():
        got = len(seen.get(topic, []))
        check(got == count, f"{topic}: read {got} messages, expected {count}")

    ns = next(t for t in manifest if t.endswith("/pose_gt"))[: -len("/pose_gt")]

    for k, (timestamp, msg) in enumerate(seen[f"{ns}/pose_gt"]):
        row = state_rows[k]
        expected_ns = start_ns + round(num(row, "t") * 1e9)
        check(timestamp == expected_ns and stamp_ns(msg.header.stamp) == expected_ns,
              f"pose_gt {k}: time {timestamp} != {expected_ns}")
        p = msg.pose.pose.position
        check([p.x, p.y, p.z] == [num(row, a) for a in "xyz"], f"pose_gt {k}: position")
        t = msg.twist.twist.linear
        check([t.x, t.y, t.z] == [num(row, a) for a in "uvw"], f"pose_gt {k}: twist")

    for k, (timestamp, msg) in enumerate(seen["/tf"]):
        row = state_rows[k]
        (tr,) = msg.transforms
        check(tr.header.frame_id == "world" and tr.child_frame_id.endswith("base_link"),
              f"/tf {k}: frames {tr.header.frame_id} -> {tr.child_frame_id}")
        v = tr.transform.translation
        check([v.x, v.y, v.z] == [num(row, a) for a in "xyz"], f"/tf {k}: translation")
        q = tr.transform.rotation
        check(abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1) < 1e-12, "/tf: unit q")

    ((_, path),) = seen[f"{ns}/eompc/path"]
    check([(p.pose.position.x, p.pose.position.y) for p in path.poses]
          == [(num(r, "ref_x"), num(r, "ref_y")) for r in steps], "path != ref_x, ref_y")
    check([stamp_ns(p.header.stamp) for p in path.poses] == times, "path stamps")

    columns = {
        "/eompc/thrust": [f"command_{j}_n" for j in range(1, 7)],
        "/eompc/thruster_power": [f"power_{j}_w" for j in range(1, 7)],
        "/eompc/tracking_error": ["position_error_m", "orientation_error_deg",
                                  "linear_velocity_error_mps", "angular_velocity_error_radps"],
    }
    for topic, keys in columns.items():
        for k, (timestamp, msg) in enumerate(seen[ns + topic]):
            check(timestamp == times[k], f"{topic} {k}: time")
            check(list(msg.data) == [num(steps[k], key) for key in keys], f"{topic} {k}: data")

    for k, (timestamp, msg) in enumerate(seen[f"{ns}/eompc/cycle"]):
        check(msg.data[0] == num(steps[k], "iterations"), f"cycle {k}: iterations")
        check(msg.data[4] == num(steps[k], "energy_wh"), f"cycle {k}: energy")
    for k, (_, msg) in enumerate(seen[f"{ns}/eompc/diagnostics"]):
        values = {kv.key: kv.value for kv in msg.status[0].values}
        check(values["status"] == steps[k]["solver_status"], f"diagnostics {k}: status")

    print(json.dumps({
        "topics": {t: len(m) for t, m in seen.items()},
        "start_time_ns": times[0],
        "last_pose": [num(end[0], a) for a in "xyz"],
    }))


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], sys.argv[3], int(sys.argv[4]))
