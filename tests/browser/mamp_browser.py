"""Helpers for the viewer's browser tests: a `mamp view` of its own on a free loopback port,
headless Chromium driven by Selenium (Debian's chromium, chromium-driver, python3-selenium), and
checks on what the page shows."""

import contextlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

from PIL import Image
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"


class Failure(AssertionError):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def wait_until(what, predicate, timeout=30.0, interval=0.05):
    """Polls predicate() until it returns something truthy; fails naming `what` after timeout."""
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise Failure(f"timed out after {timeout} s waiting for {what}")
        time.sleep(interval)


@contextlib.contextmanager
def mamp_view(mamp, args):
    """Runs `mamp view ARGS --port 0` and yields its address; stops it afterwards."""
    process = subprocess.Popen([mamp, "view", *args, "--port", "0"], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    try:
        line = process.stdout.readline()
        match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        check(match, f"mamp view did not print its address: {line!r} "
                     f"(exit {process.poll()})")
        yield f"http://127.0.0.1:{match.group(1)}/", process
    finally:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@contextlib.contextmanager
def chromium(download_dir=None, width=1280, height=820):
    """Headless Chromium as root on a closed network: no sandbox, no GPU, nothing fetched in the
    background, a profile of its own."""
    profile = tempfile.mkdtemp(prefix="mamp-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
                 "--disable-extensions", "--force-device-scale-factor=1",
                 f"--window-size={width},{height}", f"--user-data-dir={profile}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    if download_dir:
        options.add_experimental_option("prefs", {
            "download.default_directory": download_dir,
            "download.prompt_for_download": False,
        })
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    try:
        if download_dir:
            driver.execute_cdp_cmd("Browser.setDownloadBehavior",
                                   {"behavior": "allow", "downloadPath": download_dir})
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


class Console:
    """The page's console messages; every error fails the test at the next check()."""

    def __init__(self, driver):
        self.driver = driver
        self.messages = []

    def check(self, step):
        entries = self.driver.get_log("browser")
        self.messages += entries
        errors = [e for e in entries if e.get("level") in ("SEVERE", "ERROR")]
        check(not errors, f"console errors during {step}: {errors}")


def canvas_point(driver, world):
    """The canvas offset (from its centre, as Selenium's actions take it) of a workspace point."""
    return driver.execute_script(
        "const [x, y] = toCanvas(arguments[0]);"
        "return [x - canvas.clientWidth / 2, y - canvas.clientHeight / 2];", world)


def goal_centre(driver, name):
    return driver.execute_script(
        "const o = state.scene.objects.find((o) => o.name === arguments[0]);"
        "return o.goal ? centroid(transform(o.polygon, o.goal)) : null;", name)


def goal_outline_colours(driver, name, colours, tolerance=40):
    """How many canvas pixels on and near the goal outline of `name` are close to each colour."""
    return driver.execute_script("""
        const [name, colours, tolerance] = arguments;
        const o = state.scene.objects.find((o) => o.name === name);
        const points = transform(o.polygon, o.goal).map(toCanvas);
        const ratio = canvas.width / canvas.clientWidth;
        const xs = points.map((p) => p[0] * ratio), ys = points.map((p) => p[1] * ratio);
        const x0 = Math.max(0, Math.floor(Math.min(...xs)) - 4);
        const y0 = Math.max(0, Math.floor(Math.min(...ys)) - 4);
        const w = Math.min(canvas.width - x0, Math.ceil(Math.max(...xs)) + 4 - x0);
        const h = Math.min(canvas.height - y0, Math.ceil(Math.max(...ys)) + 4 - y0);
        const data = ctx.getImageData(x0, y0, w, h).data;
        const counts = colours.map(() => 0);
        for (let i = 0; i < data.length; i += 4)
          colours.forEach((c, k) => {
            if (Math.abs(data[i] - c[0]) + Math.abs(data[i + 1] - c[1]) +
                Math.abs(data[i + 2] - c[2]) <= tolerance) ++counts[k];
          });
        return counts;""", name, colours, tolerance)


def canvas_pixels(driver):
    """A digest of the canvas's pixels: equal digests mean the same picture."""
    return driver.execute_script("return canvas.toDataURL('image/png');")


def assert_not_blank(path, minimum_colours=8, minimum_fraction=0.02):
    """A screenshot that shows something: several colours, and enough pixels off the
    most common one (the background)."""
    with Image.open(path) as image:
        pixels = image.convert("RGB")
        colours = pixels.getcolors(maxcolors=1 << 20) or []
    check(len(colours) >= minimum_colours,
          f"{path}: only {len(colours)} colours; the page looks blank")
    total = sum(count for count, _ in colours)
    background = max(count for count, _ in colours)
    check((total - background) / total >= minimum_fraction,
          f"{path}: {100 * (total - background) / total:.2f} % of the pixels differ from the "
          f"background; the page looks blank")


def run_checked(command, **kwargs):
    result = subprocess.run(command, capture_output=True, text=True, **kwargs)
    check(result.returncode == 0,
          f"{' '.join(command)} exited {result.returncode}:\n{result.stdout}{result.stderr}")
    return result


def scratch_dir():
    return tempfile.mkdtemp(prefix="mamp-browser-")


def remove(path):
    shutil.rmtree(path, ignore_errors=True)


def environment_ok():
    missing = [p for p in (CHROMEDRIVER, CHROMIUM) if not os.path.exists(p)]
    check(not missing, f"missing {missing}: run scripts/install-deps.sh")


def run_test(main):
    """Runs a browser test's main(mamp, source_dir, out_dir) from the command line: exit 1 with
    the reason on a failure."""
    try:
        main(*sys.argv[1:4])
    except Failure as failure:
        print(f"FAILED: {failure}", file=sys.stderr)
        sys.exit(1)
