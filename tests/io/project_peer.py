# Reads one data set of a project file with Python's sqlite3, following the layout in
# docs/formats.md: python3 project_peer.py FILE NAME. Prints ts, t0, complete, the channel names,
# the row count, and the values at row 4321 column 1 and row 4999 column 2. Checks every chunk's
# CRC-32 (schema version 2) with Python's zlib.
import json
import sqlite3
import struct
import sys
import zlib

db = sqlite3.connect(sys.argv[1])
meta = dict(db.execute("SELECT key, value FROM meta"))
assert meta["format"] == "airmotor-project" and meta["schema_version"] == "2", meta
assert meta["byte_order"] == "little", meta
(sid, ts, t0, channels, complete), = db.execute(
    "SELECT id, ts, t0, channels, complete FROM series WHERE kind = 'dataset' AND name = ?",
    (sys.argv[2],))
names = [c["name"] for c in json.loads(channels)]
rows = []
for first, n, data, crc in db.execute(
        "SELECT first, rows, data, crc32 FROM chunks WHERE series = ? ORDER BY first", (sid,)):
    assert first == len(rows), (first, len(rows))
    assert crc == zlib.crc32(data), (first, crc, zlib.crc32(data))
    values = struct.unpack("<%dd" % (n * len(names)), data)
    rows += [values[i * len(names):(i + 1) * len(names)] for i in range(n)]
print(ts, t0, complete, ",".join(names), len(rows), repr(rows[4321][1]), repr(rows[4999][2]))
