#!/usr/bin/env python3
"""Makes the LAZ fixtures of tests/data/laz (run once; the outputs are checked in).

For each LAS point format 0-3 and 6-8 it derives a small LAS file from PDAL's autzen sample
(../shared/data/real/pdal/autzen_trim.las, BSD, see LICENSE-PDAL.txt), with fields that exercise
the LAZ models: scanner channels that switch back and forth (formats 6-8), NIR, extra bytes.
Trestle compresses each one (`trestle-cli convert --laz-chunk-size`), and the reference decoder
(tests/bench/laz-reference, npm laz-perf 0.0.7) decodes the LAZ into the .las beside it: the truth
the reader test compares Trestle's decoding with, attribute by attribute.

    python3 tests/data/laz/make-fixtures.py SHARED_PDAL_DIR TRESTLE_CLI OUT_DIR POINTS CHUNK
"""
import os
import struct
import subprocess
import sys
import tempfile

pdal, cli, out, points, chunk = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
here = os.path.dirname(os.path.abspath(__file__))
reference = os.path.join(here, "..", "..", "bench", "laz-reference", "decode.mjs")

src = open(os.path.join(pdal, "autzen_trim.las"), "rb").read()
offset, = struct.unpack_from("<I", src, 96)
length, = struct.unpack_from("<H", src, 105)
total, = struct.unpack_from("<I", src, 107)
scale = struct.unpack_from("<3d", src, 131)
origin = struct.unpack_from("<3d", src, 155)
bounds = struct.unpack_from("<6d", src, 179)
step = max(1, total // points)
records = [src[offset + i * length: offset + (i + 1) * length] for i in range(0, step * points, step)]


def extra_bytes_vlr(fields):
    """LAS 1.4 extra-bytes descriptors: (name, data type code)."""
    payload = b""
    for name, code in fields:
        payload += struct.pack("<2sBB32s4s", b"\0\0", code, 0, name.encode(), b"\0" * 4)
        payload += b"\0" * (192 - len(payload) % 192 if len(payload) % 192 else 0)
    return struct.pack("<H16sHH32s", 0, b"LASF_Spec", 4, len(payload), b"extra bytes") + payload


def header(fmt, record_length, n, vlrs):
    v14 = fmt >= 6
    size = 375 if v14 else 227
    h = bytearray(size)
    h[0:4] = b"LASF"
    h[24], h[25] = 1, 4 if v14 else 2
    h[26:26 + 14] = b"Trestle tests\0"
    h[58:58 + 14] = b"make-fixtures\0"
    struct.pack_into("<HHHIIBHI", h, 90, 1, 2026, size, size + len(vlrs), 1 if vlrs else 0, fmt,
                     record_length, 0 if v14 else n)
    struct.pack_into("<3d3d6d", h, 131, *scale, *origin, *bounds)
    if v14:
        struct.pack_into("<Q", h, 247, n)
    return bytes(h)


def point14(r, i):
    x, y, z, intensity, bits, cls, angle, user, psid = struct.unpack_from("<iiiHBBbBH", r, 0)
    ret, nret, sdir, edge = bits & 7, (bits >> 3) & 7, (bits >> 6) & 1, bits >> 7
    channel = (i // 37) % 3  # switches to new channels and back to used ones
    flags = (i // 500) & 3   # synthetic / key-point flags in runs
    return struct.pack("<iiiHBBBBhH", x, y, z, intensity, ret | (nret << 4),
                       flags | (channel << 4) | (sdir << 6) | (edge << 7), cls, user,
                       int(angle / 0.006), psid) + r[20:28]


def build(fmt):
    rows, extra = [], []
    for i, r in enumerate(records):
        p10, gps, rgb = r[:20], r[20:28], r[28:34]
        if fmt == 0:
            rows.append(p10)
        elif fmt == 1:
            rows.append(p10 + gps)
        elif fmt == 2:
            rows.append(p10 + rgb)
        elif fmt == 3:
            extra = [("quality", 1), ("range_cm", 4)]
            rows.append(p10 + gps + rgb + struct.pack("<Bh", (i * 7) % 251, (i * 131) % 30000 - 15000))
        elif fmt == 6:
            rows.append(point14(r, i))
        elif fmt == 7:
            rows.append(point14(r, i) + rgb)
        else:
            intensity, = struct.unpack_from("<H", r, 12)
            extra = [("amplitude", 3)]
            rows.append(point14(r, i) + rgb + struct.pack("<HH", (intensity * 37) & 0xFFFF, i % 977))
    vlrs = extra_bytes_vlr(extra) if extra else b""
    data = b"".join(rows)
    return header(fmt, len(rows[0]), len(rows), vlrs) + vlrs + data


os.makedirs(out, exist_ok=True)
with tempfile.TemporaryDirectory() as tmp:
    for fmt in (0, 1, 2, 3, 6, 7, 8):
        source = os.path.join(tmp, f"format{fmt}.las")
        open(source, "wb").write(build(fmt))
        laz = os.path.join(out, f"format{fmt}.laz")
        subprocess.run([cli, "convert", "-q", "--laz-chunk-size", chunk, source, laz], check=True)
        subprocess.run(["node", reference, laz, os.path.join(out, f"format{fmt}.las")], check=True)
        print(f"format {fmt}: {len(records)} points, {os.path.getsize(laz)} bytes of LAZ")
