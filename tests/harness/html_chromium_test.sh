#!/usr/bin/env bash
# The index.html pages of a sweep and of a run, opened in headless Chromium.
#
#   tests/harness/html_chromium_test.sh SALSA_EXE WORKDIR
#
# Makes a small sweep (a 4 m box room, 2 variants x 3 seeds) and one run in
# WORKDIR (emptied first), then for each index.html checks that
#   - it references nothing remote (no http:// or https://, no <script>, <link>,
#     @import or url()),
#   - every <img src> and <a href> is a relative path to a file that exists,
#     and every image is a valid PNG with a non-zero size,
#   - Chromium loads it (--dump-dom gives back the page with its heading and
#     tables) and renders it: the screenshot (WORKDIR/shots/<page>.png,
#     1280 x 2000) is not blank and shows the first figure's colours.
# Exit 0: every check holds; 1: one failed; 77: skipped, only when Chromium is
# not installed and we are not root (as root, on CI, a missing Chromium fails:
# scripts/install_deps.sh installs it).
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 SALSA_EXE WORKDIR" >&2
  exit 1
fi
SALSA=$(realpath "$1")
WORK=$2

CHROMIUM=""
for c in chromium chromium-browser google-chrome; do
  if command -v "$c" >/dev/null 2>&1; then CHROMIUM=$(command -v "$c"); break; fi
done
if [ -z "$CHROMIUM" ]; then
  if [ "$(id -u)" = 0 ]; then
    echo "FAIL: chromium is not installed (apt-get install -y chromium; scripts/install_deps.sh does it)"
    exit 1
  fi
  echo "SKIP: chromium is not installed (apt-get install -y chromium)"
  exit 77
fi
if ! command -v python3 >/dev/null 2>&1; then
  echo "FAIL: python3 is needed to check the pages and the screenshots"
  exit 1
fi

rm -rf "$WORK"
mkdir -p "$WORK/shots"
WORK=$(realpath "$WORK")
cd "$WORK" || exit 1

FAILED=0
fail() {
  echo "FAIL: $*"
  FAILED=1
}

cat > room.xml <<'EOF'
<mujoco model="box_room">
  <statistic extent="5" center="2 2 1"/>
  <visual><map znear="0.01" zfar="10"/><headlight ambient="0.5 0.5 0.5" diffuse="0.5 0.5 0.5"/></visual>
  <worldbody>
    <light pos="2 2 2.4" dir="0 0 -1"/>
    <geom name="floor" type="box" size="2 2 0.01" pos="2 2 -0.01" rgba="0.6 0.6 0.6 1"/>
    <geom name="wall_south" type="box" size="2 0.05 1.25" pos="2 -0.05 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_north" type="box" size="2 0.05 1.25" pos="2 4.05 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_west" type="box" size="0.05 2 1.25" pos="-0.05 2 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_east" type="box" size="0.05 2 1.25" pos="4.05 2 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="pillar" type="box" size="0.2 0.2 1.25" pos="2 2 1.25" rgba="0.5 0.3 0.2 1"/>
    <body name="feature_poster" pos="3.98 1 1.2">
      <geom type="box" size="0.01 0.4 0.3" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
EOF
cat > s.yaml <<'EOF'
scene: room.xml
seed: 3
camera: {width_px: 160, height_px: 120}
robot:
  start: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
path:
  - [3.0, 1.0]
  - [3.0, 3.0]
thresholds:
  odometry_final_position_error_m: {max: 1.0}
EOF
cat > spec.yaml <<'EOF'
scenarios: [s.yaml]
seeds: 1-3
grid: {slam.min_descriptor_matches: [6, 10]}
gates:
  pass_rate: {min: 0.5}
  odometry_final_position_error_m: {median: {max: 1.0}}
  anees_pose: {within_chi2_95: true}
EOF

# Exit 0 or 1 (a gate or threshold missed) both write the pages.
CI=1 "$SALSA" sweep spec.yaml --out sw -j 2 > sweep.log 2>&1
rc=$?
if [ $rc -gt 1 ]; then fail "salsa sweep exited $rc"; tail -20 sweep.log; fi
CI=1 "$SALSA" run s.yaml --out run > run.log 2>&1
rc=$?
if [ $rc -gt 1 ]; then fail "salsa run exited $rc"; tail -20 run.log; fi

cat > check.py <<'EOF'
"""check.py page PAGE MIN_IMAGES | shot SHOT FIRST_IMAGE: the checks of html_chromium_test.sh."""
import html.parser
import os
import re
import struct
import sys
import zlib


class Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.imgs, self.links = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img" and "src" in a:
            self.imgs.append(a["src"])
        if tag == "a" and "href" in a:
            self.links.append(a["href"])


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def decode_png(path):
    """(width, height, channels, rows of bytes) of an 8-bit non-interlaced PNG."""
    data = open(path, "rb").read()
    pos, idat, ihdr, palette = 8, [], None, None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = body
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + n
    w, h, depth, colour, _, _, interlace = ihdr
    if depth != 8 or interlace != 0:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, interlace {interlace})")
    ch = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    raw = zlib.decompress(b"".join(idat))
    stride = w * ch
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        cur = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(ch, stride):
                cur[i] = (cur[i] + cur[i - ch]) & 255
        elif f == 2:
            cur = bytearray((a + b) & 255 for a, b in zip(cur, prev))
        elif f == 3:
            for i in range(stride):
                left = cur[i - ch] if i >= ch else 0
                cur[i] = (cur[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = cur[i - ch] if i >= ch else 0
                b = prev[i]
                c = prev[i - ch] if i >= ch else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                cur[i] = (cur[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(cur))
        prev = cur
    if colour == 3:  # palette: expand to RGB
        rows = [b"".join(palette[3 * i:3 * i + 3] for i in r) for r in rows]
        ch = 3
    return w, h, ch, rows


def pixels(png, step=1):
    w, h, ch, rows = png
    for y in range(0, h, step):
        r = rows[y]
        for x in range(0, w, step):
            px = r[x * ch:x * ch + min(ch, 3)]
            yield (px * 3)[:3] if ch < 3 else px


def check_page(page, min_images):
    errors = []
    text = open(page, encoding="utf-8").read()
    for bad in ("http://", "https://", "<script", "<link", "@import", "url("):
        if bad in text:
            errors.append(f"{page}: references {bad!r}")
    p = Refs()
    p.feed(text)
    base = os.path.dirname(page)
    for ref in p.imgs + p.links:
        if ref.startswith("#"):
            continue
        if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", ref) or ref.startswith("/"):
            errors.append(f"{page}: not a relative link: {ref}")
            continue
        if not os.path.isfile(os.path.join(base, ref)):
            errors.append(f"{page}: missing file: {ref}")
    for src in p.imgs:
        path = os.path.join(base, src)
        if os.path.isfile(path):
            size = png_size(path)
            if size is None or size[0] == 0 or size[1] == 0:
                errors.append(f"{page}: not a valid PNG: {src}")
    if len(p.imgs) < min_images:
        errors.append(f"{page}: {len(p.imgs)} images, expected at least {min_images}")
    print(f"{page}: {len(p.imgs)} images, {len(p.links)} links")
    if p.imgs:
        print("first image:", p.imgs[0])
    return errors


def dominant_saturated(png):
    """The most frequent strongly coloured pixel value (max - min channel > 60), or None."""
    counts = {}
    for px in pixels(png, 2):
        if max(px) - min(px) > 60:
            counts[px] = counts.get(px, 0) + 1
    return max(counts, key=counts.get) if counts else None


def check_shot(shot, first_image):
    errors = []
    png = decode_png(shot)
    w, h = png[0], png[1]
    colours, non_white, total = set(), 0, 0
    for px in pixels(png, 2):
        colours.add(px)
        total += 1
        non_white += min(px) < 245
    frac = non_white / max(1, total)
    print(f"{shot}: {w}x{h}, {len(colours)} distinct colours, {100 * frac:.1f} % not white")
    if len(colours) < 100:
        errors.append(f"{shot}: only {len(colours)} distinct colours (blank page?)")
    if frac < 0.03:
        errors.append(f"{shot}: {100 * frac:.2f} % of the pixels are not white (blank page?)")
    if first_image:
        want = dominant_saturated(decode_png(first_image))
        if want is not None:
            near = sum(1 for px in pixels(png, 2) if all(abs(a - b) <= 8 for a, b in zip(px, want)))
            print(f"{shot}: {near} sampled pixels of {first_image}'s colour {tuple(want)}")
            if near < 50:
                errors.append(f"{shot}: {first_image}'s colour {tuple(want)} is not on screen (image not shown?)")
    return errors


if __name__ == "__main__":
    if sys.argv[1] == "page":
        errs = check_page(sys.argv[2], int(sys.argv[3]))
    else:
        errs = check_shot(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "")
    for e in errs:
        print("FAIL:", e)
    sys.exit(1 if errs else 0)
EOF

first_image() {  # the first <img src> of a page, as a path
  local src
  src=$(grep -o '<img src="[^"]*"' "$1" | head -1 | sed 's/<img src="//; s/"$//')
  [ -n "$src" ] && echo "$(dirname "$1")/$src"
}

chromium() {  # chromium ARGS...: headless, no network, a fresh profile each time
  local profile rc
  profile=$(mktemp -d)
  timeout 120 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync --disable-dev-shm-usage \
    --hide-scrollbars "--user-data-dir=$profile" --window-size=1280,2000 "$@"
  rc=$?
  rm -rf "$profile"
  return $rc
}

check() {  # check PAGE NAME MIN_IMAGES HEADING
  local page=$WORK/$1 name=$2 min=$3 heading=$4 rc
  if [ ! -f "$page" ]; then
    fail "$page was not written"
    return
  fi
  python3 check.py page "$page" "$min" || FAILED=1
  chromium --dump-dom "file://$page" > "shots/$name.dom.html" 2> "shots/$name.dom.log"
  rc=$?
  if [ $rc -ne 0 ]; then fail "chromium --dump-dom $page exited $rc"; tail -5 "shots/$name.dom.log"; fi
  grep -qF "$heading" "shots/$name.dom.html" || fail "$name: the DOM lacks the heading '$heading'"
  grep -q "<table" "shots/$name.dom.html" || fail "$name: the DOM has no table"
  grep -q "</html>" "shots/$name.dom.html" || fail "$name: the DOM is incomplete"
  chromium "--screenshot=$WORK/shots/$name.png" "file://$page" > "shots/$name.shot.log" 2>&1
  rc=$?
  if [ $rc -ne 0 ] || [ ! -s "shots/$name.png" ]; then
    fail "chromium --screenshot $page exited $rc"
    tail -5 "shots/$name.shot.log"
    return
  fi
  python3 check.py shot "shots/$name.png" "$(first_image "$page")" || FAILED=1
}

check sw/index.html sweep 4 "salsa sweep: spec.yaml"
check run/index.html run 3 "salsa run: s"

if [ $FAILED -ne 0 ]; then
  echo "html_chromium_test: FAILED (screenshots in $WORK/shots)"
  exit 1
fi
echo "html_chromium_test: passed (screenshots in $WORK/shots)"
exit 0
