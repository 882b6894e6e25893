"""Plays the vehicle for the eompc ROS 2 node with an independent DDS implementation
(Eclipse Cyclone DDS), on the ROS 2 wire names (`rt/<ns>/...`, `pkg::msg::dds_::Type_`).

It publishes odometry on pose_gt at 50 Hz along a scripted motion (yaw crossing +pi), a fixed
target on eompc/target, and a set of bad messages (NaN, a non-unit quaternion, stale, future
and backward stamps, a burst); then stops publishing, and finally sends SIGTERM to the node.
Everything received (six thruster inputs, thrusts, diagnostics) and sent is written as JSON
for the Rust test (tests/node_interop.rs) to check.

    python peer.py --domain 101 --node-pid 1234 --out result.json
"""

import argparse
import json
import math
import os
import signal
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from cyclonedds.core import Listener, Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402

import ros2_types as m  # noqa: E402

# ROS 2's default profile, as the node sets it; plain CDR (XCDR1) like ROS 2's rmw.
QOS = Qos(
    Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)),
    Policy.Durability.Volatile,
    Policy.History.KeepLast(10),
    Policy.DataRepresentation(use_cdrv0_representation=True),
)

RATE_HZ = 50.0
ORIGIN = (33.75, 0.0, -2.0)


def stamp_of(ns):
    return m.Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def ns_of(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def quaternion(roll, pitch, yaw):
    sr, cr = math.sin(roll / 2), math.cos(roll / 2)
    sp, cp = math.sin(pitch / 2), math.cos(pitch / 2)
    sy, cy = math.sin(yaw / 2), math.cos(yaw / 2)
    return m.Quaternion(
        x=sr * cp * cy - cr * sp * sy,
        y=cr * sp * cy + sr * cp * sy,
        z=cr * cp * sy - sr * sp * cy,
        w=cr * cp * cy + sr * sp * sy,
    )


def scripted_state(t):
    """The continuous state at t: yaw crosses +pi at t = 1.6 s."""
    x0, y0, z0 = ORIGIN
    return [
        x0 + 0.2 * math.sin(0.5 * t), y0 + 0.1 * t, z0 - 0.05 * t,
        0.02 * math.sin(t), -0.01 * math.cos(t), math.pi - 0.4 + 0.25 * t,
        0.1, 0.05 * math.sin(t), -0.02, 0.01, -0.005, 0.25,
    ]


def odometry(state, stamp_ns, ns):
    zero = [0.0] * 36
    return m.Odometry(
        header=m.Header(stamp=stamp_of(stamp_ns), frame_id="world"),
        child_frame_id=f"{ns.strip('/')}/base_link",
        pose=m.PoseWithCovariance(
            pose=m.Pose(position=m.Point(*state[0:3]), orientation=quaternion(*state[3:6])),
            covariance=zero,
        ),
        twist=m.TwistWithCovariance(
            twist=m.Twist(linear=m.Vector3(*state[6:9]), angular=m.Vector3(*state[9:12])),
            covariance=zero,
        ),
    )


class Recorder:
    def __init__(self):
        self.lock = threading.Lock()
        self.thrusters = [[] for _ in range(6)]
        self.thrust = []
        self.diagnostics = []

    def reader(self, dp, topic_name, cls, sink):
        topic = Topic(dp, topic_name, cls, qos=QOS)

        def on_data(reader):
            now = time.time_ns()
            for sample in reader.take(N=100):
                if not isinstance(sample, cls):  # instance state changes when the node exits
                    continue
                with self.lock:
                    sink(now, sample)

        return DataReader(dp, topic, qos=QOS, listener=Listener(on_data_available=on_data))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--namespace", default="/rexrov2")
    ap.add_argument("--node-pid", type=int, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--publish-s", type=float, default=5.0)
    ap.add_argument("--silence-s", type=float, default=2.0)
    ap.add_argument("--discovery-timeout-s", type=float, default=30.0)
    args = ap.parse_args()
    ns = args.namespace.rstrip("/")
    dp = DomainParticipant(args.domain)
    rec = Recorder()

    def thruster_sink(i):
        return lambda now, s: rec.thrusters[i].append(
            {"t_ns": now, "stamp_ns": ns_of(s.header.stamp), "data": s.data})

    readers = [rec.reader(dp, f"rt{ns}/thrusters/id_{i}/input", m.FloatStamped, thruster_sink(i))
               for i in range(6)]
    readers.append(rec.reader(dp, f"rt{ns}/eompc/thrust", m.Float64MultiArray,
                              lambda now, s: rec.thrust.append(
                                  {"t_ns": now, "data": list(s.data)})))

    def diag_sink(now, s):
        for st in s.status:
            rec.diagnostics.append({
                "t_ns": now, "stamp_ns": ns_of(s.header.stamp), "level": st.level,
                "name": st.name, "message": st.message,
                "values": {kv.key: kv.value for kv in st.values},
            })

    readers.append(rec.reader(dp, f"rt{ns}/eompc/diagnostics", m.DiagnosticArray, diag_sink))
    pose_writer = DataWriter(dp, Topic(dp, f"rt{ns}/pose_gt", m.Odometry, qos=QOS), qos=QOS)
    target_writer = DataWriter(dp, Topic(dp, f"rt{ns}/eompc/target", m.Odometry, qos=QOS), qos=QOS)

    # Discovery both ways: our writers matched, the node's diagnostics arriving.
    deadline = time.time() + args.discovery_timeout_s
    while time.time() < deadline:
        with rec.lock:
            heard = len(rec.diagnostics) > 0
        if heard and pose_writer.get_matched_subscriptions() and target_writer.get_matched_subscriptions():
            break
        time.sleep(0.05)
    else:
        print("peer: the node was not discovered", file=sys.stderr)
        return 3
    time.sleep(0.3)

    x0, y0, z0 = ORIGIN
    target = [x0 + 1.0, y0 - 0.5, z0 - 0.3, 0.0, 0.0, -math.pi + 0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    for _ in range(3):
        target_writer.write(odometry(target, time.time_ns(), ns))
        time.sleep(0.05)
    time.sleep(0.3)

    sent, bad = [], []
    last_good = 0
    period = 1.0 / RATE_HZ
    start = time.monotonic()
    publish_start_ns = time.time_ns()
    ticks = int(args.publish_s * RATE_HZ)
    for k in range(ticks):
        next_t = start + k * period
        while time.monotonic() < next_t:
            time.sleep(min(0.002, max(0.0, next_t - time.monotonic())))
        t = k * period
        state = scripted_state(t)
        now = time.time_ns()
        pose_writer.write(odometry(state, now, ns))
        sent.append({"stamp_ns": now, "state": state})
        last_good = now
        if k == 50:  # NaN position
            s = list(state)
            s[0] = float("nan")
            st = time.time_ns()
            pose_writer.write(odometry(s, st, ns))
            bad.append({"stamp_ns": st, "kind": "nan"})
        elif k == 75:  # quaternion of norm 0.5
            msg = odometry(state, time.time_ns(), ns)
            q = msg.pose.pose.orientation
            msg.pose.pose.orientation = m.Quaternion(q.x / 2, q.y / 2, q.z / 2, q.w / 2)
            pose_writer.write(msg)
            bad.append({"stamp_ns": ns_of(msg.header.stamp), "kind": "quaternion"})
        elif k == 100:  # 2 s old
            st = time.time_ns() - 2_000_000_000
            pose_writer.write(odometry(state, st, ns))
            bad.append({"stamp_ns": st, "kind": "stale"})
        elif k == 125:  # 2 s ahead
            st = time.time_ns() + 2_000_000_000
            pose_writer.write(odometry(state, st, ns))
            bad.append({"stamp_ns": st, "kind": "future"})
        elif k == 150:  # older than the last accepted one, but not stale
            st = last_good - 50_000_000
            pose_writer.write(odometry(state, st, ns))
            bad.append({"stamp_ns": st, "kind": "out_of_order"})
        elif k == 175:  # a burst of 40 valid states within a millisecond or so
            for j in range(40):
                st = time.time_ns() + j
                pose_writer.write(odometry(state, st, ns))
                sent.append({"stamp_ns": st, "state": state, "burst": True})
                last_good = st
    publish_end_ns = time.time_ns()
    time.sleep(args.silence_s)
    sigterm_ns = time.time_ns()
    os.kill(args.node_pid, signal.SIGTERM)
    time.sleep(1.5)
    with rec.lock:
        result = {
            "target": target, "sent": sent, "bad": bad,
            "thrusters": rec.thrusters, "thrust": rec.thrust, "diagnostics": rec.diagnostics,
            "publish_start_ns": publish_start_ns, "publish_end_ns": publish_end_ns,
            "sigterm_ns": sigterm_ns,
        }
    with open(args.out, "w") as f:
        json.dump(result, f)
    print(f"peer: sent {len(sent)} states and {len(bad)} bad ones; received "
          f"{len(rec.thrust)} thrust arrays, {len(rec.diagnostics)} diagnostics", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
