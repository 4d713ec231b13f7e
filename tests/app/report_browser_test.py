#!/usr/bin/env python3
"""`oitref report` in a real headless browser (Debian's chromium-headless-shell or chromium),
driven over the DevTools protocol on a pipe (--remote-debugging-pipe: no port, no extra
package). The page must load with no console error, no exception and no request beyond the
file itself; every image must decode (naturalWidth > 0), before and after the controls are
used; each plot must have a point per strategy (per strategy and frame for a camera path); the
wipe, the flip, the strategy picker and the frame slider must do what they say; and a
screenshot is taken and decoded. A broken copy of the page must fail the same checks, so that
they are not vacuous. Exits 77 (skipped) only when no browser is installed.

    report_browser_test.py OITREF WORK_DIR"""
import base64
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

OITREF, WORK = sys.argv[1:3]
BROWSERS = ["/usr/bin/chromium-headless-shell", "/usr/bin/chromium"]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


class Browser:
    """A headless Chromium spoken to over --remote-debugging-pipe (fd 3 in, fd 4 out, JSON
    messages separated by NUL)."""

    def __init__(self, binary):
        r3, self.w3 = os.pipe()
        self.r4, w4 = os.pipe()
        self.profile = tempfile.mkdtemp()

        def child():
            os.dup2(r3, 3)
            os.dup2(w4, 4)

        self.process = subprocess.Popen(
            [binary, "--headless", "--remote-debugging-pipe", "--no-sandbox", "--disable-gpu",
             "--no-first-run", "--hide-scrollbars", f"--user-data-dir={self.profile}",
             "--window-size=1400,1000", "about:blank"],
            pass_fds=(3, 4), preexec_fn=child, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)
        os.close(r3)
        os.close(w4)
        self.next_id, self.buffer, self.events = 0, b"", []
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget",
                                 {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Page", "Network"):
            self.call(f"{domain}.enable", session=True)

    def receive(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise TimeoutError("the browser did not answer")
            chunk = os.read(self.r4, 1 << 20)
            if not chunk:
                raise RuntimeError("the browser closed the pipe")
            self.buffer += chunk
        message, _, self.buffer = self.buffer.partition(b"\0")
        return json.loads(message)

    def call(self, method, params=None, session=False, timeout=60):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = self.session
        os.write(self.w3, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            m = self.receive(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m["result"]
            self.events.append(m)

    def wait_for(self, event, timeout=60):
        deadline = time.time() + timeout
        while True:
            for k, m in enumerate(self.events):
                if m.get("method") == event:
                    return self.events.pop(k)
            self.events.append(self.receive(deadline))

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                           "returnByValue": True}, session=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression[:60]}...: {r['exceptionDetails']}")
        return r["result"].get("value")

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


DECODE_ALL = """Promise.all([...document.images].map(i => i.decode()
    .then(() => [i.className || i.alt, i.naturalWidth])
    .catch(e => [i.className || i.alt, 0, String(e)])))"""


def problems(browser):
    """What went wrong so far: exceptions, console errors, logged errors, network requests."""
    found = []
    for m in browser.events:
        method, p = m.get("method"), m.get("params", {})
        if method == "Runtime.exceptionThrown":
            found.append("exception: " + p["exceptionDetails"].get("text", "") + " " +
                         str(p["exceptionDetails"].get("exception", {}).get("description", "")))
        elif method == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert", "warning"):
            found.append(f"console.{p['type']}: {[a.get('value') for a in p['args']]}")
        elif method == "Log.entryAdded" and p["entry"]["level"] in ("error", "warning"):
            found.append(f"log {p['entry']['level']}: {p['entry']['text']}")
        elif method == "Network.requestWillBeSent":
            url = p["request"]["url"]
            if not (url.startswith("data:") or url.startswith("file:")):
                found.append("a request: " + url)
    return found


def open_page(browser, page):
    browser.events.clear()
    browser.call("Page.navigate", {"url": "file://" + os.path.abspath(page)}, session=True)
    browser.wait_for("Page.loadEventFired")


def check_page(browser, page, docs, name):
    """Every check on a report of `docs`; returns the problems found (empty when it passes)."""
    found = []
    open_page(browser, page)
    decoded = browser.evaluate(DECODE_ALL)
    expected = sum(6 + 1 + len(d["strategies"]) for d in docs if d["out"] and d["strategies"])
    if len(decoded) != expected:
        found.append(f"{len(decoded)} images on the page, {expected} expected")
    found += [f"image {d} does not decode" for d in decoded if d[1] <= 0]
    for k, d in enumerate(docs):
        n, frames = len(d["strategies"]), d["scene"]["frames"]
        counts = browser.evaluate(f"""(() => {{ const s = document.getElementById('scene-{k}');
            return ['plot-time', 'plot-memory', 'plot-frames'].map(
                c => s.querySelectorAll('svg.' + c + ' circle.point').length); }})()""")
        want = [n, n, n * frames if frames > 1 else 0]
        if counts != want:
            found.append(f"scene {k}: plot points {counts}, expected {want}")
    # The controls, on the first scene with images and frames.
    k = next((k for k, d in enumerate(docs) if d["out"] and d["scene"]["frames"] > 1), None)
    if k is not None:
        d = docs[k]
        last = d["scene"]["frames"] - 1
        state = browser.evaluate(f"""(() => {{
            const s = document.getElementById('scene-{k}');
            const data = JSON.parse(s.querySelector('script.images').textContent);
            const pick = s.querySelector('select.pick'), frame = s.querySelector('input.frame');
            const test = s.querySelector('.compare img.test');
            const wipe = s.querySelector('input.wipe');
            const out = {{}};
            pick.value = data.strategies[1].id; pick.dispatchEvent(new Event('change'));
            out.picked = test.src === data.strategies[1].image[0];
            frame.value = {last}; frame.dispatchEvent(new Event('input'));
            out.framed = test.src === data.strategies[1].image[{last}] &&
                s.querySelector('.compare img.truth').src === data.truth.image[{last}] &&
                s.querySelector('img.map-flip').src === data.strategies[1].flip[{last}];
            out.framesDiffer = data.strategies[1].image[0] !== data.strategies[1].image[{last}];
            wipe.value = 30; wipe.dispatchEvent(new Event('input'));
            out.wiped = test.style.clipPath;
            s.querySelector('button.flip').click();
            out.flipped = test.style.clipPath;
            s.querySelector('button.flip').click();
            out.back = test.style.clipPath;
            s.querySelectorAll('.gallery figure')[3].click();
            out.gallery = pick.value === data.strategies[2].id;
            return out; }})()""")
        expected_state = {"picked": True, "framed": True, "framesDiffer": True,
                          "wiped": "inset(0px 0px 0px 30%)", "flipped": "inset(0px 0px 0px 100%)",
                          "back": "inset(0px 0px 0px 30%)", "gallery": True}
        if state != expected_state:
            found.append(f"the controls: {state}, expected {expected_state}")
        decoded = browser.evaluate(DECODE_ALL)
        found += [f"after the controls, image {d} does not decode" for d in decoded if d[1] <= 0]
    shot = browser.call("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True},
                        session=True)
    png = base64.b64decode(shot["data"])
    with open(os.path.join(WORK, name + ".png"), "wb") as f:
        f.write(png)
    from skimage import io
    pixels = io.imread(os.path.join(WORK, name + ".png"))
    if pixels.ndim != 3 or pixels.shape[0] < 1000 or pixels.std() == 0:
        found.append(f"the screenshot {pixels.shape} is blank or small")
    return found + problems(browser)


# Strategy ids a results file from elsewhere may hold, each an attempt to run a script or to
# break the page's own: an HTML comment opening inside the JSON block ("<!--<script>" once
# stopped the page's script), a block closed early, an attribute broken out of, an event handler.
HOSTILE_IDS = ["<!--<script>", "</script><script>window.pwned = 1</script>",
               '"><img src=x onerror="window.pwned = 2">', "x' onmouseover='window.pwned = 3"]


def check_hostile_ids(browser, doc, file, w):
    """A report of a results file whose strategy ids are HOSTILE_IDS still works, shows the ids
    as text, and runs nothing of theirs; its policy allows no inline script or style but the
    page's own."""
    hostile = json.loads(json.dumps(doc))
    for s, text in zip(hostile["strategies"], HOSTILE_IDS):
        s["id"] = text
    # Beside the original, so that its images are found.
    path = os.path.join(os.path.dirname(file), "hostile.json")
    with open(path, "w") as f:
        json.dump(hostile, f)
    run(["report", path, "--out", w("hostile.html")])
    page = open(w("hostile.html")).read()
    policy = page[page.index("Content-Security-Policy"):].split(">", 1)[0]
    check("unsafe-inline" not in policy and "script-src 'sha256-" in policy and
          "style-src 'sha256-" in policy, f"the policy: {policy}")
    found = check_page(browser, w("hostile.html"), [hostile], "hostile")
    check(not found, "the report of hostile ids: " + "; ".join(found))
    state = browser.evaluate("""(() => ({
        pwned: window.pwned === undefined ? null : window.pwned,
        options: [...document.querySelectorAll('select.pick option')].map(o => o.textContent),
        rows: [...document.querySelectorAll('table.errors code')].map(c => c.textContent),
        scripts: document.querySelectorAll('script').length }))()""")
    check(state["pwned"] is None, f"a hostile id ran a script: {state['pwned']}")
    ids = [s["id"] for s in hostile["strategies"]]
    check(state["options"] == ids and state["rows"][:len(ids)] == ids,
          f"the ids shown: {state['options']}, {state['rows']}, expected {ids}")
    check(state["scripts"] == 2, f"{state['scripts']} script elements, expected the data and the "
          "page's own")


def run(args, expect=0):
    r = subprocess.run([OITREF] + args, capture_output=True, text=True)
    if r.returncode != expect:
        sys.exit(f"oitref {' '.join(args)}: exit {r.returncode}\n{r.stdout}{r.stderr}")
    return r


def main():
    browser_binary = next((b for b in BROWSERS if os.access(b, os.X_OK)), None)
    if browser_binary is None:
        print("SKIPPED: no headless Chromium (tools/run-tests.sh installs Debian's "
              "chromium-headless-shell; it could not be installed here)")
        sys.exit(77)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    w = lambda name: os.path.join(WORK, name)
    run(["render", "--scene", "three-objects", "--width", "48", "--height", "32", "--strategy",
         "presort-lf", "--out", w("renders"), "--quiet"])
    runs = [
        (["--scene", "three-meshes-pan", "--width", "64", "--height", "40", "--frames", "3",
          "--strategy", "presort-lf,wboit,kbuffer,mboit", "--out", w("path")], 0),
        (["--scene", "planes:n=8,width=48,height=40", "--strategy", "all", "--out", w("planes")], 0),
        (["--scene", "three-objects", "--image", w("renders/presort-lf.png"), "--strategy",
          "wboit,peel", "--out", w("image")], 0),
        (["--scene", "planes:n=6,alpha=0.5,width=32,height=24,order=f2b", "--strategy",
          "blend-unsorted", "--exact"], 3),  # no --out: a table without images, and a failure
    ]
    files = []
    for k, (args, code) in enumerate(runs):
        files.append(w(f"r{k}.json"))
        run(["validate", "--quiet"] + args + ["--json", files[-1]], code)
    docs = [json.load(open(f)) for f in files]
    run(["report"] + files + ["--out", w("report.html"), "--title", "oitref <test> & report"])

    browser = Browser(browser_binary)
    try:
        found = check_page(browser, w("report.html"), docs, "report")
        check(not found, "the report: " + "; ".join(found))
        # A broken copy must fail: a script error, an image that does not decode, a missing
        # plot point and a request for something outside the page.
        page = open(w("report.html")).read()
        broken = page.replace('<circle class="point"', '<circle class="gone"', 1)
        broken = broken.replace("</body>", '<img src="data:image/png;base64,AAAA">'
                                '<script>undefinedFunction();</script>'
                                '<img src="https://example.invalid/x.png"></body>')
        broken = broken.replace("img-src data:", "img-src data: https:")
        # The policy runs only the page's own script: the broken copy's is allowed by its hash
        # (hashlib's, which also checks oitref's own SHA-256, as the real page's script runs).
        digest = base64.b64encode(hashlib.sha256(b"undefinedFunction();").digest()).decode()
        broken = broken.replace("script-src ", f"script-src 'sha256-{digest}' ", 1)
        with open(w("broken.html"), "w") as f:
            f.write(broken)
        found = check_page(browser, w("broken.html"), docs, "broken")
        for what in ("images on the page", "does not decode", "plot points", "exception",
                     "a request"):
            check(any(what in f for f in found), f"the broken page passes the '{what}' check: "
                  f"{found}")
        check_hostile_ids(browser, docs[1], files[1], w)
    finally:
        browser.close()
    for f in failures:
        print("FAIL:", f)
    print(f"report of {len(docs)} results files checked in {browser_binary}; screenshot "
          f"{w('report.png')}; {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
