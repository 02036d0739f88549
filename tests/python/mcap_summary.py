#!/usr/bin/env python3
"""Reads an MCAP log with the `mcap` package's reader (written by Foxglove, not by this
project) and prints what it holds as one JSON object, for a test to hold against the run:

    mcap_summary.py LOG.mcap [LOG-2.mcap ...]

- `channels`: per topic its schema's name and encoding, its message encoding;
- `counts`: messages per topic, counted while iterating every message (all parts together);
- `statistics`: the message counts each file's summary states, summed;
- `first`, `last`: the first and last message of each topic, decoded;
- `faults`: every `/faults` message, decoded, in log-time order;
- `violations`: messages that do not hold to their channel's JSON Schema (the keys it
  requires and no other, the types it names, one level of nesting), with the first few.

Exits 2 when the mcap package is missing.
"""

import json
import sys
from collections import defaultdict

try:
    from mcap.reader import make_reader
except ImportError:
    print("the mcap package is not installed (pip install mcap)", file=sys.stderr)
    sys.exit(2)

TYPES = {
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "string": lambda v: isinstance(v, str),
    "null": lambda v: v is None,
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
}


def violations(value, schema, path, out, depth=0):
    kinds = schema.get("type")
    if kinds is not None:
        kinds = kinds if isinstance(kinds, list) else [kinds]
        if not any(TYPES[k](value) for k in kinds):
            out.append(f"{path}: {value!r} is not {kinds}")
            return
    if "enum" in schema and value not in schema["enum"]:
        out.append(f"{path}: {value!r} not in {schema['enum']}")
    properties = schema.get("properties")
    if isinstance(value, dict) and properties is not None and depth < 3:
        for key in schema.get("required", []):
            if key not in value:
                out.append(f"{path}: no {key}")
        for key, item in value.items():
            if key not in properties:
                out.append(f"{path}: {key} is not in the schema")
            else:
                violations(item, properties[key], f"{path}.{key}", out, depth + 1)


def main():
    channels = {}
    counts = defaultdict(int)
    statistics = defaultdict(int)
    first, last = {}, {}
    faults = []
    found = []
    for path in sys.argv[1:]:
        with open(path, "rb") as stream:
            reader = make_reader(stream)
            summary = reader.get_summary()
            topic_of = {cid: c.topic for cid, c in summary.channels.items()}
            for cid, count in summary.statistics.channel_message_counts.items():
                statistics[topic_of[cid]] += count
            for schema, channel, message in reader.iter_messages(log_time_order=True):
                topic = channel.topic
                channels[topic] = {
                    "schema": schema.name,
                    "schema_encoding": schema.encoding,
                    "message_encoding": channel.message_encoding,
                }
                decoded = json.loads(message.data)
                bad = []
                violations(decoded, json.loads(schema.data), topic, bad)
                found.extend(bad)
                counts[topic] += 1
                first.setdefault(topic, decoded)
                last[topic] = decoded
                if topic == "/faults":
                    faults.append(decoded)
    print(
        json.dumps(
            {
                "channels": channels,
                "counts": counts,
                "statistics": statistics,
                "first": first,
                "last": last,
                "faults": faults,
                "violations": {"count": len(found), "first": found[:10]},
            }
        )
    )


if __name__ == "__main__":
    main()
