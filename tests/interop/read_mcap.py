"""Decode an MCAP file with the MCAP project's own Python reader and ROS 2 decoder
(`mcap`, `mcap-ros2-support`: the ros2msg/CDR decoding Foxglove uses, independent of
eompc's), and print per topic: schema name, message count, and the first and last message as
plain numbers, as one JSON object.

    python read_mcap.py run.mcap
"""

import json
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def plain(topic, msg):
    if topic.endswith("pose_gt") or topic.endswith("reference"):
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        t = msg.twist.twist
        return {"stamp": [msg.header.stamp.sec, msg.header.stamp.nanosec],
                "frame_id": msg.header.frame_id, "child_frame_id": msg.child_frame_id,
                "position": [p.x, p.y, p.z], "orientation": [q.x, q.y, q.z, q.w],
                "linear": [t.linear.x, t.linear.y, t.linear.z],
                "angular": [t.angular.x, t.angular.y, t.angular.z]}
    if topic.endswith("/input"):
        return {"stamp": [msg.header.stamp.sec, msg.header.stamp.nanosec], "data": msg.data}
    if topic.endswith("thrust"):
        return {"data": list(msg.data), "label": msg.layout.dim[0].label}
    if topic.endswith("diagnostics"):
        return {"values": {kv.key: kv.value for kv in msg.status[0].values}}
    return {}


def main(path):
    out = {}
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        out["profile"] = reader.get_header().profile
        for schema, channel, message, msg in reader.iter_decoded_messages():
            entry = out.setdefault(channel.topic, {"schema": schema.name, "count": 0})
            entry["count"] += 1
            entry.setdefault("first", plain(channel.topic, msg))
            entry["last"] = plain(channel.topic, msg)
            entry["last_log_time"] = message.log_time
    print(json.dumps(out))


if __name__ == "__main__":
    main(sys.argv[1])
