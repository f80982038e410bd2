"""A plan as one self-contained HTML file (issue 14): `mamp view scene --plan plan.json --export
page.html` writes a page that refers to nothing outside itself (checked on its text), and that
Chromium opens from file:// and plays as the served page does: the scene drawn, the slider and
the canvas moving, events jumping, `?t=` honoured, no request made and no console error.

usage: exported_page_test.py MAMP SOURCE_DIR OUT_DIR"""

import json
import os
import re
import time

from selenium.webdriver.common.by import By

import mamp_browser as mb

# What would make a page load something: HTML attributes naming a resource, elements that
# embed one, CSS imports and urls, and any absolute address. (The inlined script does hold
# fetch() and '/api/...' for the served page; that the exported one calls neither is checked in
# the browser below, where it must make no request at all.)
FORBIDDEN = [r"<[^>]*\s(src|href|srcset|poster|data|action)\s*=", r"<link\b", r"<iframe",
             r"<img\b", r"<object\b", r"<embed\b", r"@import", r"(?<![a-z])url\(", r"[a-z]+://",
             r"//[a-z0-9.-]+\.[a-z]{2,}/"]


def main(mamp, source_dir, out_dir):
    mb.environment_ok()
    started = time.monotonic()
    work = mb.scratch_dir()
    scene = os.path.join(source_dir, "scenes/handoff.yaml")
    plan = os.path.join(work, "plan.json")
    page = os.path.join(work, "handoff plan.html")  # a space: the file:// address is escaped
    mb.run_checked([mamp, "plan", scene, "-o", plan])
    mb.run_checked([mamp, "view", scene, "--plan", plan, "--export", page])
    with open(page, encoding="utf-8") as f:
        text = f.read()
    for pattern in FORBIDDEN:
        match = re.search(pattern, text, re.IGNORECASE)
        mb.check(not match, f"the exported page holds {match and match.group(0)!r} "
                            f"(pattern {pattern}): it must load nothing")
    with open(plan, encoding="utf-8") as f:
        makespan = json.load(f)["makespan"]

    with mb.chromium() as driver:
        console = mb.Console(driver)
        address = "file://" + page.replace(" ", "%20")
        driver.get(address + "?t=3")
        mb.wait_until("the scene's title", lambda: driver.find_element(By.ID, "title").text ==
                      "handoff")
        status = driver.find_element(By.ID, "status").text
        mb.check(status.startswith("exported"), f"status {status!r}")
        mb.check(not driver.find_element(By.ID, "plan-button").is_displayed(),
                 "an exported page cannot plan, yet shows the Plan button")
        slider = driver.find_element(By.ID, "time")
        mb.check(abs(float(slider.get_attribute("max")) - makespan) < 1e-9,
                 f"slider max {slider.get_attribute('max')} vs makespan {makespan}")
        mb.check(abs(float(slider.get_attribute("value")) - 3) < 1e-9, "?t=3 was not honoured")
        at3 = mb.canvas_pixels(driver)
        shot = os.path.join(out_dir, "browser-exported-page.png")
        driver.save_screenshot(shot)
        mb.assert_not_blank(shot)

        driver.execute_script("setTime(0);")
        at0 = mb.canvas_pixels(driver)
        mb.check(at0 != at3, "the plan looks the same at 0 s and 3 s")
        driver.find_element(By.ID, "play").click()
        time.sleep(0.8)
        playing = float(slider.get_attribute("value"))
        mb.check(playing > 0.5, f"the slider did not move while playing: {playing}")
        mb.check(mb.canvas_pixels(driver) != at0, "the canvas did not change while playing")

        event = driver.find_elements(By.CSS_SELECTOR, "#events li")[1]
        target = float(event.get_attribute("data-t"))
        event.click()
        mb.check(abs(float(slider.get_attribute("value")) - target) < 0.011,
                 "clicking an event did not jump to it")

        resources = driver.execute_script(
            "return performance.getEntriesByType('resource').map((e) => e.name);")
        mb.check(not resources, f"the exported page loaded {resources}")
        console.check("the exported page")
    mb.remove(work)
    print(f"exported page as expected in {time.monotonic() - started:.1f} s")


if __name__ == "__main__":
    mb.run_test(main)
