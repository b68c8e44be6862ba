"""Headless Chromium for the HTML reports (`reckon study`, `reckon reproduce
all`): Debian's Chromium loads a report from the file system with logging on
stderr; the harness collects console messages, the DOM the browser builds,
and decodes the screenshot (PNG filters undone, pixels counted) to tell a
blank page from a drawn one. A test without chromium exits 77 (skipped).
"""
import os
import shutil
import struct
import subprocess
import sys
import zlib


def browser_or_skip():
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not browser:
        print("SKIP: chromium is not installed (scripts/setup.sh installs it)")
        sys.exit(77)
    return browser


def load(browser, report, work, window="1200,1600"):
    """(failures, dom text, screenshot path) of REPORT opened in headless Chromium."""
    failures = []
    base = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0",
            f"--user-data-dir={os.path.join(work, 'profile')}", "--no-first-run", "--disable-extensions"]
    url = "file://" + os.path.abspath(report)
    shot = os.path.join(work, os.path.splitext(os.path.basename(report))[0] + ".png")
    s = subprocess.run(base + [f"--screenshot={shot}", f"--window-size={window}", url], capture_output=True, text=True,
                       timeout=180)
    console = [l for l in s.stderr.splitlines() if ":CONSOLE" in l or "Uncaught" in l]
    if console:
        failures.append(f"console messages: {console[:3]}")
    if not os.path.isfile(shot):
        failures.append(f"no screenshot (exit {s.returncode}): {s.stderr[-500:]}")
    d = subprocess.run(base + ["--dump-dom", url], capture_output=True, text=True, timeout=180)
    console = [l for l in d.stderr.splitlines() if ":CONSOLE" in l or "Uncaught" in l]
    if console:
        failures.append(f"console messages (dump-dom): {console[:3]}")
    failures += screenshot_failures(shot)
    return failures, d.stdout, shot


def png_pixels(path):
    """(width, height, channels, rows of bytes) of an 8-bit PNG, filters undone."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            if depth != 8:
                raise ValueError(f"bit depth {depth}")
            ch = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), w * ch, [], bytearray(w * ch)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b, c = prev[i], (prev[i - ch] if i >= ch else 0)
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, ch, rows



def screenshot_failures(shot):
    """[] when the screenshot has ink (>= 1 % dark samples, >= 8 colours), else why not."""
    if not os.path.isfile(shot):
        return []
    w, h, ch, rows = png_pixels(shot)
    total = dark = 0
    colours = set()
    for row in rows[::4]:
        for x in range(0, w, 4):
            px = row[x * ch:x * ch + min(ch, 3)]
            total += 1
            if min(px) < 200:
                dark += 1
            colours.add(px)
    if dark / total < 0.01 or len(colours) < 8:
        return [f"screenshot {w}x{h} looks blank: {dark}/{total} dark samples, {len(colours)} colours"]
    print(f"screenshot {w}x{h}: {100 * dark / total:.1f}% dark samples, {len(colours)} colours")
    return []
