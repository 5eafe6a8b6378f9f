#!/usr/bin/env python3
"""Reads a `normc eval --record` file back with the Python `mcap` package (an MCAP
reader independent of the Rust crate that wrote it) and checks it against what the run
is known to have produced.

    python3 compiler/eval/tests/read_mcap.py RUN.mcap [EXPECT.json]

Without EXPECT.json it checks the file's own consistency: the five topics with their
schemas and encodings, one message per topic per tick (the `ticks` of the `normnav.run`
metadata record), log times 100 ms apart from 0, grids whose data fills
`column_count` x rows. With EXPECT.json (written by the Rust test `record.rs`) it also
checks the tick count, the grid size and resolution, the start pose and the values of
given cells of given ticks. Exit code 0 when every check passes, 1 otherwise.
"""

import base64
import json
import sys

from mcap.reader import make_reader

TOPICS = {
    "/costmap/spatial": "foxglove.Grid",
    "/costmap/kinematic": "foxglove.Grid",
    "/plan": "foxglove.PosesInFrame",
    "/robot/pose": "foxglove.PoseInFrame",
    "/speed": "normnav.Speed",
}
TICK_NS = 100_000_000

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def grid_cells(message):
    """The grid's bytes, and its width and height in cells."""
    data = base64.b64decode(message["data"])
    width = message["column_count"]
    rows = len(data) // message["row_stride"] if message["row_stride"] else 0
    check(rows * message["row_stride"] == len(data), "a grid's data is whole rows")
    check(message["row_stride"] == width * message["cell_stride"], "row_stride = column_count x cell_stride")
    return data, width, rows


def cell(message, data, ix, iy, field):
    offsets = {f["name"]: f["offset"] for f in message["fields"]}
    return data[iy * message["row_stride"] + ix * message["cell_stride"] + offsets[field]]


def main():
    path = sys.argv[1]
    expect = json.load(open(sys.argv[2])) if len(sys.argv) > 2 else None
    with open(path, "rb") as f:
        reader = make_reader(f)
        header = reader.get_header()
        check(header.library.startswith("normnav-eval"), f"library {header.library!r}")
        summary = reader.get_summary()
        channels = {c.topic: c for c in summary.channels.values()}
        check(sorted(channels) == sorted(TOPICS), f"topics {sorted(channels)}")
        for topic, name in TOPICS.items():
            c = channels.get(topic)
            if c is None:
                continue
            schema = summary.schemas[c.schema_id]
            check(c.message_encoding == "json", f"{topic}: message encoding {c.message_encoding}")
            check(schema.name == name and schema.encoding == "jsonschema", f"{topic}: schema {schema.name}")
            json.loads(schema.data)
        runs = [m for m in reader.iter_metadata() if m.name == "normnav.run"]
        check(len(runs) == 1, "one normnav.run metadata record")
        ticks = int(runs[0].metadata["ticks"]) if runs else -1
        if expect is not None:
            check(ticks == expect["ticks"], f"ticks {ticks}, the run had {expect['ticks']}")
            check(runs[0].metadata.get("scenario") == expect["scenario"], "the scenario's id")
            check(runs[0].metadata.get("method") == expect["method"], "the method")

        counts = {topic: 0 for topic in TOPICS}
        found = 0
        wanted = {}
        if expect is not None:
            for c in expect["cells"]:
                wanted.setdefault((c["topic"], c["tick"]), []).append(c)
        for _schema, channel, message in reader.iter_messages(log_time_order=True):
            topic = channel.topic
            k = counts[topic]
            counts[topic] = k + 1
            check(message.log_time == k * TICK_NS, f"{topic}: message {k} at {message.log_time} ns")
            check(message.publish_time == message.log_time, f"{topic}: publish time")
            body = json.loads(message.data)
            stamp = body["timestamp"]
            check(stamp["sec"] * 10**9 + stamp["nsec"] == message.log_time, f"{topic}: timestamp")
            if TOPICS[topic] == "foxglove.Grid":
                data, width, height = grid_cells(body)
                if expect is not None:
                    check(width == expect["width"] and height == expect["height"], f"{topic}: {width} x {height}")
                    check(abs(body["cell_size"]["x"] - expect["resolution"]) < 1e-12, f"{topic}: resolution")
                for c in wanted.get((topic, k), []):
                    found += 1
                    got = cell(body, data, c["ix"], c["iy"], c["field"])
                    check(got == c["value"], f"{topic} tick {k} cell ({c['ix']}, {c['iy']}) {c['field']}: {got}, expected {c['value']}")
                    origin = body["pose"]["position"]
                    check(abs(origin["x"] - c["origin"][0]) < 1e-9 and abs(origin["y"] - c["origin"][1]) < 1e-9, f"{topic} tick {k}: origin")
            if topic == "/robot/pose" and k == 0 and expect is not None:
                p = body["pose"]["position"]
                check(abs(p["x"] - expect["start"][0]) < 1e-9 and abs(p["y"] - expect["start"][1]) < 1e-9, "the first pose is the start")
        for topic, n in counts.items():
            check(n == ticks, f"{topic}: {n} messages for {ticks} ticks")
        if expect is not None:
            check(found == len(expect["cells"]), f"{found} of {len(expect['cells'])} expected cells found")

    if failures:
        for f in failures:
            print(f"read_mcap.py: FAILED: {f}", file=sys.stderr)
        return 1
    print(f"read_mcap.py: ok: {len(TOPICS)} topics, {ticks} ticks each, {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
