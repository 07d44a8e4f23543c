#!/usr/bin/env python3
"""The page of `hexcmap view` opened in headless Chromium (software WebGL).

Usage: test_view_page.py HEXCMAP [--faults]

Without --faults: writes the page of a generated mesh (column 5 2 3) and of
a generated aligned pair (pillow-pair 3 3 1, then `hexcmap align`), opens
each in headless Chromium as it opens (shaded, antialiased, singular curves
in front) and flat (#flat=1&curves=0&bedges=0: unlit, not antialiased, so
every pixel of a face is exactly its component's colour) from the default
camera and from the opposite one (az=215&el=-25), and checks the
screenshots and the DOM:
  - the page says it is ready and logged no error (the DOM's error list,
    and Chromium's console log on stderr: no console message at all);
  - no view is blank (one colour covers at most 3/4 of it, and at least a
    tenth of it is not background);
  - each mesh shows, over the two flat sides, exactly the colours of its
    components that have a boundary quad (counted here from `hexcmap
    base-complex -o X.mesh`, ref = component, not from the page): at
    least as many distinct component colours as it has components on its
    boundary, and none of a component inside;
  - every type of singular curve that `hexcmap info --json` lists shows in
    its colour (unlit: within 12 per channel);
  - the scaled Jacobian histogram counts every hex;
  - hovering a point of the first view well inside a face (a pointermove
    sent by a script the test adds to a copy of the page) names the block
    there: its component is the one whose colour is drawn under the
    pointer (flat), a x b x c equals its hex count, and so does the
    component's hex count where blocks are components;
  - the Table 1 row in the DOM equals `hexcmap align --json`'s numbers.

With --faults: the same checks on pages broken on purpose (the script
throws, console.error is called, the components all get one colour, the
curves are not drawn, nothing is drawn, hovering names the wrong block, a
Table 1 number is off); each
broken page must fail the check it breaks, so that the checks can fail.

Exit status 0: passed; 1: failed; 77: skipped (no chromium on PATH).
PNG screenshots are decoded here with zlib (no imaging library needed).
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77
WINDOW = (1400, 800)


# ---- PNG ------------------------------------------------------------------

def read_png(path):
    """(width, height, rows): rows[y] is a bytes of RGB triples."""
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError(path + ': not a PNG')
    pos, idat, width = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b'IHDR':
            width, height, depth, colour, _, _, interlace = struct.unpack('>IIBBBBB', body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise ValueError('%s: PNG of depth %d, colour type %d, interlace %d not read here'
                                 % (path, depth, colour, interlace))
            channels = 3 if colour == 2 else 4
        elif kind == b'IDAT':
            idat.append(body)
        elif kind == b'IEND':
            break
    raw = zlib.decompress(b''.join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        at = y * (stride + 1)
        f, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        if f == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b, c = prev[i], prev[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        if channels == 4:
            del line[3::4]
        rows.append(bytes(line))
    return width, height, rows


def colour_counts(rows, rect):
    """Counter {(r, g, b): pixels} over rect (x, y, w, h)."""
    x, y, w, h = rect
    counts = {}
    for row in rows[y:y + h]:
        seg = row[3 * x:3 * (x + w)]
        for i in range(0, len(seg), 3):
            c = seg[i:i + 3]
            counts[c] = counts.get(c, 0) + 1
    return {tuple(k): v for k, v in counts.items()}


def rgb(hex_colour):
    v = int(hex_colour[1:], 16)
    return (v >> 16 & 255, v >> 8 & 255, v & 255)


def shaded_match(pixel, palette):
    """Index of the palette colour that pixel is, shaded (pixel = k colour,
    k in [0.5, 1.02], within 4 per channel, and no other palette colour
    within twice that distance), or None."""
    fits = []
    for i, c in enumerate(palette):
        cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2]
        if cc == 0:
            continue
        k = (pixel[0] * c[0] + pixel[1] * c[1] + pixel[2] * c[2]) / cc
        if 0.5 <= k <= 1.02:
            fits.append((max(abs(pixel[j] - k * c[j]) for j in range(3)), i))
    fits.sort()
    if not fits or fits[0][0] > 4 or (len(fits) > 1 and fits[1][0] < 2 * fits[0][0] + 2):
        return None
    return fits[0][1]


# ---- hexcmap and its files ---------------------------------------------------

def run(args, **kw):
    r = subprocess.run(args, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        raise RuntimeError('%s exited %d:\n%s%s' % (' '.join(args), r.returncode, r.stdout, r.stderr))
    return r.stdout


def medit_hexes(medit_path):
    """(hexes, refs) of a MEDIT file."""
    tokens = open(medit_path).read().split()
    at = tokens.index('Hexahedra')
    n = int(tokens[at + 1])
    rows = [tokens[at + 2 + 9 * i: at + 11 + 9 * i] for i in range(n)]
    return [[int(v) for v in t[:8]] for t in rows], [int(t[8]) for t in rows]


def boundary_components(medit_path):
    """Components (hex refs) with a boundary quad, from a MEDIT file."""
    tokens = open(medit_path).read().split()
    at = tokens.index('Hexahedra')
    n = int(tokens[at + 1])
    hexes, refs = [], []
    for i in range(n):
        t = tokens[at + 2 + 9 * i: at + 11 + 9 * i]
        hexes.append([int(v) for v in t[:8]])
        refs.append(int(t[8]))
    faces = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (0, 4, 7, 3), (1, 2, 6, 5))
    seen = {}
    for h, vs in enumerate(hexes):
        for f in faces:
            key = tuple(sorted(vs[i] for i in f))
            seen.setdefault(key, []).append(h)
    return {refs[hs[0]] for hs in seen.values() if len(hs) == 1}


def curve_types(info_json):
    return {k.split()[0] for k, n in info_json['singular_curves_by_type'].items() if n > 0}


# ---- the browser ---------------------------------------------------------------

def chromium():
    for name in (os.environ.get('HEXCMAP_CHROMIUM'), 'chromium', 'chromium-browser', 'google-chrome'):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def open_page(browser, page, hash_, work, tag, wait=False):
    """Screenshot, DOM and console lines of the page opened at #hash_
    (wait: let 5 s of virtual time pass first, for animation frames)."""
    png = os.path.join(work, tag + '.png')
    if os.path.exists(png):
        os.remove(png)
    url = 'file://' + os.path.abspath(page) + ('#' + hash_ if hash_ else '')
    args = [browser, '--headless', '--no-sandbox', '--disable-dev-shm-usage', '--no-first-run',
            '--use-angle=swiftshader', '--enable-unsafe-swiftshader',  # software WebGL (no GPU in CI)
            '--enable-logging=stderr', '--v=0', '--force-device-scale-factor=1', '--hide-scrollbars',
            '--window-size=%d,%d' % WINDOW, '--screenshot=' + png, '--dump-dom', url]
    if wait:
        args[-3:-3] = ['--virtual-time-budget=5000']
    env = dict(os.environ, DBUS_SESSION_BUS_ADDRESS='disabled:')
    r = subprocess.run(args, capture_output=True, text=True, timeout=180, cwd=work, env=env)
    if not os.path.exists(png):
        raise RuntimeError('chromium wrote no screenshot (exit %d):\n%s' % (r.returncode, r.stderr[-3000:]))
    console = [line for line in r.stderr.splitlines() if ':CONSOLE' in line]
    return png, r.stdout, console


def attribute(dom, element_id, name):
    m = re.search(r'<[^>]*\bid="%s"[^>]*>' % re.escape(element_id), dom)
    if not m:
        return None
    a = re.search(r'\b%s="([^"]*)"' % re.escape(name), m.group(0))
    return a.group(1).replace('&quot;', '"').replace('&amp;', '&') if a else None


def element_text(dom, element_id):
    m = re.search(r'<(\w+)[^>]*\bid="%s"[^>]*>(.*?)</\1>' % re.escape(element_id), dom, re.S)
    return m.group(2) if m else None


# ---- the checks ------------------------------------------------------------------

class Page_check:
    """Opens a page from two sides and records what fails."""

    def __init__(self, browser, work, page, expected, tag):
        self.browser, self.work, self.page, self.expected, self.tag = browser, work, page, expected, tag
        self.failures = []

    def fail(self, check, message):
        self.failures.append((check, message))

    # The default view (shaded, antialiased, curves in front), then the two
    # sides flat (unlit, not antialiased) without curves and B-edges, where
    # every pixel of a face is exactly its component's colour.
    SHOTS = ('', 'flat=1&curves=0&bedges=0', 'flat=1&curves=0&bedges=0&az=215&el=-25')

    def run(self, shots=SHOTS):
        seen = [set() for _ in self.expected['meshes']]
        curve_pixels = {}
        for s, hash_ in enumerate(shots):
            flat = 'flat=1' in hash_
            png, dom, console = open_page(self.browser, self.page, hash_, self.work, '%s-%d' % (self.tag, s))
            self.check_dom(dom, console, first=s == 0)
            if any(c == 'ready' for c, _ in self.failures):
                return self.failures
            palette = json.loads(element_text(dom, 'hexcmap-palette'))
            viewports = json.loads(attribute(dom, 'hexcmap-status', 'data-viewports'))
            width, height, rows = read_png(png)
            background = rgb(palette['background'])
            for v in viewports:
                mi = v['mesh']
                rect = (max(0, v['x']), max(0, v['y']), min(v['w'], width - v['x']), min(v['h'], height - v['y']))
                counts = colour_counts(rows, rect)
                total = sum(counts.values())
                top = max(counts.values())
                if top > 0.75 * total or len(counts) < 3:
                    self.fail('blank', '%s shot %d mesh %d: one colour covers %d of %d pixels' % (self.tag, s, mi, top, total))
                non_bg = sum(n for c, n in counts.items() if max(abs(c[j] - background[j]) for j in range(3)) > 2)
                if non_bg < 0.1 * total:
                    self.fail('blank', '%s shot %d mesh %d: %d of %d pixels are not background' % (self.tag, s, mi, non_bg, total))
                comps = [rgb(c) for c in palette['meshes'][mi]['components']]
                if len(set(comps)) != len(comps):
                    self.fail('colours', '%s mesh %d: two components have one colour in the palette' % (self.tag, mi))
                if flat:
                    index = {c: i for i, c in enumerate(comps)}
                    for c, n in counts.items():
                        for d in ((0, 0, 0),) + tuple(x for x in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))):
                            i = index.get((c[0] + d[0], c[1] + d[1], c[2] + d[2]))
                            if i is not None:
                                seen[mi].add(i)
                                break
                else:
                    for t, colour in palette['curves'].items():
                        want = rgb(colour)
                        n = sum(k for c, k in counts.items() if max(abs(c[j] - want[j]) for j in range(3)) <= 12)
                        curve_pixels[(mi, t)] = curve_pixels.get((mi, t), 0) + n
        for mi, m in enumerate(self.expected['meshes']):
            if any('flat=1' in h for h in shots):
                wrong = sorted(seen[mi] - m['boundary_components'])
                if wrong:
                    self.fail('colours', '%s mesh %d: the colours of components %s, not on the boundary, are drawn'
                              % (self.tag, mi, wrong))
                if len(seen[mi]) < len(m['boundary_components']):
                    self.fail('colours', '%s mesh %d: %d distinct component colours seen, %d components on the boundary'
                              % (self.tag, mi, len(seen[mi]), len(m['boundary_components'])))
                else:
                    print('  %s mesh %d: %d distinct component colours seen (%d components on the boundary)'
                          % (self.tag, mi, len(seen[mi]), len(m['boundary_components'])))
            if any('flat=1' not in h for h in shots):
                for t in sorted(m['curve_types']):
                    n = curve_pixels.get((mi, t), 0)
                    if n < 30:
                        self.fail('curves', '%s mesh %d: %d pixels of the colour of the %s curves' % (self.tag, mi, n, t))
                    else:
                        print('  %s mesh %d: %s curves: %d pixels of their colour' % (self.tag, mi, t, n))
        return self.failures

    # Hovering a point of the first view well inside a face: a script added
    # to a copy of the page (the test's, not the page's) reads the drawn
    # canvas back, takes the point nearest the view's centre whose 9 x 9
    # pixels are one component colour, records it and its colour, and
    # dispatches a pointermove there.  (In the DOM's own layout: headless
    # Chromium takes screenshots at another window height than it lays the
    # page out for --dump-dom.)
    PROBE = """<script>
(function () {
  var st = document.getElementById('hexcmap-status');
  var v = JSON.parse(st.getAttribute('data-viewports'))[0];
  var c = document.getElementById('canvas'), box = c.getBoundingClientRect();
  var copy = document.createElement('canvas');
  copy.width = c.width; copy.height = c.height;
  var g = copy.getContext('2d');
  g.drawImage(c, 0, 0);
  var img = g.getImageData(0, 0, copy.width, copy.height).data, sx = c.width / box.width, sy = c.height / box.height;
  var palette = JSON.parse(document.getElementById('hexcmap-palette').textContent).meshes[0].components;
  function hex(x, y) {
    var i = 4 * (Math.floor((y - box.top) * sy) * copy.width + Math.floor((x - box.left) * sx));
    return '#' + [img[i], img[i + 1], img[i + 2]].map(function (b) { return ('0' + b.toString(16)).slice(-2); }).join('');
  }
  var cx = v.x + Math.floor(v.w / 2), cy = v.y + Math.floor(v.h / 2);
  for (var r = 0; r < Math.min(v.w, v.h) / 2 - 6; r += 3) {
    var steps = [[r, 0], [-r, 0], [0, r], [0, -r], [r, r], [-r, -r], [r, -r], [-r, r]];
    for (var s = 0; s < steps.length; ++s) {
      var x = cx + steps[s][0], y = cy + steps[s][1], want = hex(x, y), same = palette.indexOf(want) >= 0;
      for (var j = -4; same && j <= 4; ++j)
        for (var i = -4; same && i <= 4; ++i) same = hex(x + i, y + j) === want;
      if (same) {
        st.setAttribute('data-probe', x + ',' + y + ',' + want);
        c.dispatchEvent(new PointerEvent('pointermove', { clientX: x + 0.5, clientY: y + 0.5, bubbles: true }));
        return;
      }
    }
  }
})();
</script>
</body>"""

    def check_pick(self):
        """The hovered block's numbers: its component is the one whose
        colour is drawn under the pointer (flat shot), a x b x c = its hex
        count, and (where blocks are components) that component's hex count."""
        text = open(self.page, encoding='utf-8').read()
        probe_page = os.path.join(self.work, self.tag + '-probe.html')
        open(probe_page, 'w', encoding='utf-8').write(text.replace('</body>', self.PROBE, 1))
        png, dom, console = open_page(self.browser, probe_page, 'flat=1&curves=0&bedges=0', self.work,
                                      self.tag + '-probe', wait=True)
        self.check_dom(dom, console, first=False)
        probe = attribute(dom, 'hexcmap-status', 'data-probe')
        if not probe:
            self.fail('pick', '%s: no point inside a face of the first view to hover' % self.tag)
            return
        under = probe.split(',')[2]
        pick = element_text(dom, 'pick') or ''
        m = re.search(r'block (\d+) \(component (\d+)\): (\d+) x (\d+) x (\d+), (\d+) hexes', pick)
        if not m:
            self.fail('pick', '%s: hovering %s shows %r, not a block' % (self.tag, probe, pick))
            return
        block, comp, a, b, c, n = map(int, m.groups())
        palette = json.loads(element_text(dom, 'hexcmap-palette'))['meshes'][0]['components']
        want = self.expected['meshes'][0]
        problems = []
        if comp >= len(palette) or palette[comp] != under:
            problems.append('the colour under the pointer is %s, component %d is %s'
                            % (under, comp, palette[comp] if comp < len(palette) else None))
        if a * b * c != n:
            problems.append('%d x %d x %d is not %d hexes' % (a, b, c, n))
        if want['blocks_are_components'] and want['component_hexes'].get(comp) != n:
            problems.append('component %d has %s hexes' % (comp, want['component_hexes'].get(comp)))
        if problems:
            self.fail('pick', '%s: hovering %s shows %r: %s' % (self.tag, probe, pick, '; '.join(problems)))
        else:
            print('  %s: hovering %s shows %r' % (self.tag, probe, pick))

    def check_dom(self, dom, console, first):
        state = attribute(dom, 'hexcmap-status', 'data-state')
        errors = element_text(dom, 'hexcmap-errors')
        if errors is None or errors.strip():
            self.fail('errors', '%s: errors in the page: %s' % (self.tag, errors))
        if console:
            self.fail('errors', '%s: console messages:\n    %s' % (self.tag, '\n    '.join(console)))
        if state != 'ready':
            self.fail('ready', '%s: page state %r, not ready' % (self.tag, state))
            return
        if not first:
            return
        print('  %s: ready %s ms after navigation (script: decode %s, WebGL context %s, geometry %s, first frame %s)' % (
            (self.tag,) + tuple(attribute(dom, 'hexcmap-status', 'data-%s-ms' % k) if k else attribute(dom, 'hexcmap-status', 'data-ms')
                                for k in ('', 'decode', 'context', 'build', 'render'))))
        counts = json.loads(attribute(dom, 'histogram', 'data-counts'))
        for mi, m in enumerate(self.expected['meshes']):
            if sum(counts[mi]) != m['hexes']:
                self.fail('histogram', '%s mesh %d: the histogram counts %d hexes of %d' % (self.tag, mi, sum(counts[mi]), m['hexes']))
        table = self.expected.get('table1')
        if table is None:
            return
        cells = dict(re.findall(r'<td data-key="([^"]+)" data-value="([^"]+)"', dom))
        for key, want in table.items():
            if key not in cells:
                self.fail('table1', '%s: no %s in the page' % (self.tag, key))
                continue
            got = float(cells[key])
            if isinstance(want, int) and not isinstance(want, bool):
                ok = got == want
            else:
                ok = abs(got - want) <= 1e-12 * max(1.0, abs(want))
            if not ok:
                self.fail('table1', '%s: %s is %r in the page, %r in hexcmap align --json' % (self.tag, key, got, want))
        if not any(c == 'table1' for c, _ in self.failures):
            print('  %s: Table 1 row equals align --json (%s)' % (self.tag, ', '.join('%s %s' % kv for kv in table.items())))


def table1_of(align_json):
    return {'hexes_before': align_json['hexes_before'], 'hexes_after': align_json['hexes_after'],
            'components_before': align_json['components_before'], 'components_after': align_json['components_after'],
            'ar': align_json['ar'], 'sj_before.min': align_json['sj_before']['min'],
            'sj_before.mean': align_json['sj_before']['mean'], 'sj_after.min': align_json['sj_after']['min'],
            'sj_after.mean': align_json['sj_after']['mean'], 'hausdorff_ratio': align_json['hausdorff_ratio']}


def expected_mesh(hexcmap, mesh, work):
    """What the page must show of a mesh, found without the page."""
    stem = os.path.splitext(os.path.basename(mesh))[0]
    bc = os.path.join(work, stem + '-bc.mesh')
    run([hexcmap, 'base-complex', mesh, '-o', bc, '--force'])
    info = json.loads(run([hexcmap, 'info', mesh, '--json']))
    bcj = json.loads(run([hexcmap, 'base-complex', mesh, '--json']))
    _, refs = medit_hexes(bc)
    counts = {}
    for r in refs:
        counts[r] = counts.get(r, 0) + 1
    return {'boundary_components': boundary_components(bc), 'curve_types': curve_types(info), 'hexes': info['hexes'],
            'component_hexes': counts, 'blocks_are_components': bcj['blocks'] == bcj['components']}


def prepare(hexcmap, work):
    """The two pages and what they must show."""
    col = os.path.join(work, 'column.mesh')
    run([hexcmap, 'generate', 'column', '5', '2', '3', '-o', col])
    col_page = os.path.join(work, 'column.html')
    run([hexcmap, 'view', col, '-o', col_page])
    pair, aligned = os.path.join(work, 'pair.mesh'), os.path.join(work, 'pair-aligned.mesh')
    run([hexcmap, 'generate', 'pillow-pair', '3', '3', '1', '-o', pair])
    align = json.loads(run([hexcmap, 'align', pair, '-o', aligned, '--json']))
    pair_page = os.path.join(work, 'pair.html')
    run([hexcmap, 'view', pair, aligned, '-o', pair_page, '--title', 'pillow pair'])
    return [
        ('column', col_page, {'meshes': [expected_mesh(hexcmap, col, work)]}),
        ('pair', pair_page, {'meshes': [expected_mesh(hexcmap, pair, work), expected_mesh(hexcmap, aligned, work)],
                             'table1': table1_of(align)}),
    ]


# Pages broken on purpose: (name, page, the check that must fail, [(text, replacement)]).
# Each check named passes on the unbroken pages (the test without --faults).
FAULTS = [
    ('script throws', 'column', 'ready',
     [("var data = JSON.parse(document.getElementById('hexcmap-data').textContent);",
       "throw new Error('injected fault');")]),
    ('console.error', 'column', 'errors',
     [("    rebuildSurfaces();\n    rebuildTubes();\n", "    rebuildSurfaces();\n    rebuildTubes();\n    console.error('injected');\n")]),
    ('one colour for all components', 'column', 'colours',
     [("return this.palette[this.component[h]];", "return this.palette[0];")]),
    ('curves not drawn', 'pair', 'curves',
     [("m.tubes.visible = state.curves;", "m.tubes.visible = false;")]),
    ('nothing drawn', 'column', 'blank',
     [("        renderer.render(m.scene, camera);\n", "")]),
    ('hover names the wrong block', 'pair', 'pick',
     [("      this.quadHex[s] = h;\n", "      this.quadHex[s] = 0;\n")]),
    ('a Table 1 number off', 'pair', 'table1',
     [('data-key="components_after" data-value="', 'data-key="components_after" data-value="1')]),
]


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    hexcmap, faults = sys.argv[1], '--faults' in sys.argv[2:]
    browser = chromium()
    if not browser:
        print('SKIPPED: chromium is not on PATH (Debian package chromium; scripts/install-deps.sh installs it)')
        return SKIP
    work = tempfile.mkdtemp(prefix='hexcmap-view-')
    try:
        pages = prepare(hexcmap, work)
        if not faults:
            failures = []
            for tag, page, expected in pages:
                print('%s: %s (%d bytes)' % (tag, page, os.path.getsize(page)))
                check = Page_check(browser, work, page, expected, tag)
                check.run()
                check.check_pick()
                failures += check.failures
            for check, message in failures:
                print('FAILED [%s] %s' % (check, message))
            print('view page test: %s' % ('FAILED' if failures else 'passed'))
            return 1 if failures else 0
        by_tag = {tag: (page, expected) for tag, page, expected in pages}
        bad = 0
        for name, tag, must_fail, edits in FAULTS:
            page, expected = by_tag[tag]
            text = open(page, encoding='utf-8').read()
            for old, new in edits:
                if text.count(old) != 1:
                    print('FAILED: fault %r: %r occurs %d times in the page (update the test)' % (name, old, text.count(old)))
                    bad += 1
                    break
                text = text.replace(old, new)
            else:
                broken = os.path.join(work, 'broken.html')
                open(broken, 'w', encoding='utf-8').write(text)
                # the shots the check needs: the flat ones for the colours
                shots = Page_check.SHOTS if must_fail == 'colours' else Page_check.SHOTS[:1]
                check = Page_check(browser, work, broken, expected, 'broken')
                if must_fail == 'pick':
                    check.check_pick()
                else:
                    check.run(shots)
                got = check.failures
                checks = sorted({c for c, _ in got})
                if must_fail in checks:
                    print('fault %r: caught by [%s] (failed: %s)' % (name, must_fail, ', '.join(checks)))
                else:
                    print('FAILED: fault %r: check [%s] did not fail (failed: %s)' % (name, must_fail, ', '.join(checks) or 'none'))
                    bad += 1
        print('view page fault test: %s' % ('FAILED' if bad else 'passed'))
        return 1 if bad else 0
    finally:
        if os.environ.get('HEXCMAP_KEEP_VIEW_TEST'):
            print('kept ' + work)
        else:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())
