"""Runs the example analysis/python/diagram_and_data.py and checks its figure: a PNG (signature and header
chunk) of the size the script asks for (12 x 5 inches at 100 dpi), with content (not a blank canvas)."""
import pathlib
import struct
import subprocess
import sys
import zlib

script, folder = sys.argv[1], pathlib.Path(sys.argv[2])
folder.mkdir(parents=True, exist_ok=True)
figure = folder / "diagram_and_data.png"
figure.unlink(missing_ok=True)
run = subprocess.run([sys.executable, script, "--out", str(figure)], capture_output=True, text=True, timeout=800)
print(run.stdout, run.stderr)
assert run.returncode == 0, run.returncode
data = figure.read_bytes()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
length, kind, width, height = struct.unpack(">I4sII", data[8:24])
assert kind == b"IHDR" and (width, height) == (1200, 500), (kind, width, height)
assert zlib.crc32(data[12:29]) == struct.unpack(">I", data[29:33])[0], "damaged header chunk"
# A drawn figure of this size compresses to tens of kB; an empty canvas to about 5 kB.
assert len(data) > 30_000, len(data)
print(f"{figure}: PNG {width} x {height}, {len(data)} bytes")
