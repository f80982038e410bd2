"""The viewer in a real browser, as a person would use it (issue 14): open koga1992; drag OBJ_1's
goal onto an obstacle (red, with the reason); drag it back (green); turn a goal with the wheel;
plan with RRTConnect (the summary shows the sequence); play (the canvas changes and the slider
moves); click an event (the time jumps there); save the scene (the file passes `mamp check` and
holds the edited goal). Screenshots of steps 2 and 6 go to OUT_DIR; the console stays free of
errors throughout.

usage: viewer_scenario_test.py MAMP SOURCE_DIR OUT_DIR"""

import math
import os
import time

import yaml
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select

import mamp_browser as mb

RED = (176, 0, 32)     # a goal whose checks fail (viewer.js)
GREEN = (42, 110, 42)  # a goal whose checks pass


def step(number, text):
    print(f"step {number}: {text}", flush=True)


def drag(driver, canvas, start, end, steps=12):
    """A mouse drag on the canvas between two workspace points, through intermediate moves."""
    x0, y0 = mb.canvas_point(driver, start)
    x1, y1 = mb.canvas_point(driver, end)
    actions = ActionChains(driver, duration=20)
    actions.move_to_element_with_offset(canvas, round(x0), round(y0)).click_and_hold()
    for k in range(1, steps + 1):
        f = k / steps
        actions.move_to_element_with_offset(canvas, round(x0 + f * (x1 - x0)),
                                            round(y0 + f * (y1 - y0)))
    actions.release().perform()


def failed_checks(driver):
    # One script call: the list is redrawn as answers arrive, and an element found by one call
    # may be gone by the next.
    return driver.execute_script(
        "return [...document.querySelectorAll('#checks li.failed')].map((e) => e.innerText);")


def object_goal(driver, name):
    return driver.execute_script(
        "return state.scene.objects.find((o) => o.name === arguments[0]).goal;", name)


def main(mamp, source_dir, out_dir):
    mb.environment_ok()
    downloads = mb.scratch_dir()
    started = time.monotonic()
    # One second per query keeps RRTConnect's unsolvable sequencing query short.
    with mb.mamp_view(mamp, [os.path.join(source_dir, "scenes/koga1992.yaml"),
                             "--time-limit", "1"]) as (address, _), \
            mb.chromium(download_dir=downloads) as driver:
        console = mb.Console(driver)

        step(1, "open koga1992")
        driver.get(address)
        mb.wait_until("the scene's title", lambda: driver.find_element(By.ID, "title").text ==
                      "koga1992")
        canvas = driver.find_element(By.ID, "scene")
        mb.wait_until("all checks passing", lambda: driver.find_elements(
            By.CSS_SELECTOR, "#checks li.passed"))
        original = object_goal(driver, "OBJ_1")
        console.check("opening the page")

        step(2, "drag OBJ_1's goal onto block_b: red, with the reason")
        drag(driver, canvas, mb.goal_centre(driver, "OBJ_1"), [16.2, 4.2])
        reasons = mb.wait_until("a failing check of OBJ_1's goal", lambda: [
            t for t in failed_checks(driver) if t.startswith("OBJ_1: goal")])
        mb.check(any("obstacle 'block_b'" in t for t in reasons),
                 f"the reason should name block_b: {reasons}")
        moved = object_goal(driver, "OBJ_1")
        mb.check(math.hypot(moved[0] - 16.2, moved[1] - 4.2) < 0.3
                 and math.hypot(moved[0] - original[0], moved[1] - original[1]) > 5,
                 f"the goal did not move there: {moved}")
        red, green = mb.goal_outline_colours(driver, "OBJ_1", [RED, GREEN])
        mb.check(red >= 30 and green == 0, f"the goal should be drawn red: {red} red, "
                                           f"{green} green pixels")
        screenshot2 = os.path.join(out_dir, "browser-step2-goal-on-obstacle.png")
        driver.save_screenshot(screenshot2)
        mb.assert_not_blank(screenshot2)
        console.check("step 2")

        step(3, "drag it back: green")
        drag(driver, canvas, mb.goal_centre(driver, "OBJ_1"), original[:2])
        mb.wait_until("OBJ_1's goal checks passing again", lambda: not any(
            t.startswith("OBJ_1: goal") for t in failed_checks(driver)) and math.hypot(
                *(a - b for a, b in zip(object_goal(driver, "OBJ_1")[:2], original[:2]))) < 0.3)
        mb.check(not failed_checks(driver), f"checks still fail: {failed_checks(driver)}")
        red, green = mb.goal_outline_colours(driver, "OBJ_1", [RED, GREEN])
        mb.check(green >= 30 and red == 0, f"the goal should be drawn green: {red} red, "
                                           f"{green} green pixels")
        console.check("step 3")

        step(4, "turn OBJ_1's goal with the wheel")
        before = object_goal(driver, "OBJ_1")
        x, y = mb.canvas_point(driver, mb.goal_centre(driver, "OBJ_1"))
        origin = ScrollOrigin.from_element(canvas, round(x), round(y))
        ActionChains(driver).scroll_from_origin(origin, 0, -120).perform()
        ActionChains(driver).scroll_from_origin(origin, 0, -120).perform()
        # The page sends the goal once the wheel rests; wait for the server to have both notches.
        server_goal = ("return fetch('/api/state').then((r) => r.json())"
                       ".then((s) => s.scene.objects.find((o) => o.name === 'OBJ_1').goal)")
        turned = mb.wait_until("the turned goal at the server", lambda: (
            lambda goal: goal if abs(goal[2] - before[2]) > math.radians(9) else None)(
                driver.execute_script(server_goal)))
        turn = math.degrees(turned[2] - before[2])
        mb.check(abs(turn - 10) < 1e-6, f"two wheel notches should turn the goal 10 degrees, not "
                                         f"{turn:.4f}")
        mb.check(abs(turned[0] - before[0]) < 1e-9 and abs(turned[1] - before[1]) < 1e-9,
                 "turning moved the goal")
        mb.wait_until("the checks after turning", lambda: driver.find_elements(
            By.CSS_SELECTOR, "#checks li.passed"))
        console.check("step 4")

        step(5, "RRTConnect as the object planner, then Plan")
        Select(driver.find_element(By.ID, "object-planner")).select_by_value("RRTConnect")
        previous = driver.find_element(By.ID, "status").text
        driver.find_element(By.ID, "plan-button").click()
        status = mb.wait_until("the plan", lambda: (
            lambda text: text if text not in (previous, "") and not text.startswith("planning")
            else None)(driver.find_element(By.ID, "status").text), timeout=120)
        mb.check(status == "planned; the plan validates", f"status: {status!r}")
        summary = dict(zip([e.text for e in driver.find_elements(By.CSS_SELECTOR, "#summary dt")],
                           [e.text for e in driver.find_elements(By.CSS_SELECTOR, "#summary dd")]))
        mb.check(summary.get("sequence") == "OBJ_3, OBJ_1, OBJ_2",
                 f"the summary's sequence: {summary}")
        events = driver.find_elements(By.CSS_SELECTOR, "#events li")
        mb.check(len(events) >= 6, f"only {len(events)} events listed")
        console.check("step 5")

        step(6, "play: the canvas changes over time and the slider moves")
        slider = driver.find_element(By.ID, "time")
        if driver.execute_script("return playing;"):
            driver.find_element(By.ID, "play").click()  # pause what Plan started
        driver.execute_script("setTime(0);")
        first = (float(slider.get_attribute("value")), mb.canvas_pixels(driver))
        driver.find_element(By.ID, "play").click()
        time.sleep(1.0)
        second = (float(slider.get_attribute("value")), mb.canvas_pixels(driver))
        time.sleep(1.0)
        third = (float(slider.get_attribute("value")), mb.canvas_pixels(driver))
        mb.check(first[0] < second[0] < third[0],
                 f"the slider should move on: {first[0]}, {second[0]}, {third[0]}")
        mb.check(len({first[1], second[1], third[1]}) == 3, "the canvas did not change")
        screenshot6 = os.path.join(out_dir, "browser-step6-playing.png")
        driver.save_screenshot(screenshot6)
        mb.assert_not_blank(screenshot6)
        console.check("step 6")

        step(7, "click an event: the time jumps there")
        event = driver.find_elements(By.CSS_SELECTOR, "#events li")[3]
        target = float(event.get_attribute("data-t"))
        event.click()
        shown = float(slider.get_attribute("value"))
        mb.check(abs(shown - target) < 0.011, f"the slider shows {shown}, the event is at {target}")
        clock = driver.find_element(By.ID, "clock").text
        mb.check(clock.startswith(f"{target:.2f} /"), f"the clock shows {clock!r}")
        mb.check(not driver.execute_script("return playing;"), "still playing after the click")
        console.check("step 7")

        step(8, "save the scene: it passes mamp check and holds the edited goal")
        driver.find_element(By.ID, "save-scene").click()
        saved = os.path.join(downloads, "scene.yaml")
        mb.wait_until("the downloaded scene", lambda: os.path.exists(saved) and not any(
            f.endswith(".crdownload") for f in os.listdir(downloads)))
        mb.run_checked([mamp, "check", saved])
        with open(saved, encoding="utf-8") as f:
            scene = yaml.safe_load(f)
        goal = next(o["goal"] for o in scene["objects"] if o["name"] == "OBJ_1")
        mb.check(all(abs(a - b) < 1e-9 for a, b in zip(goal, turned)),
                 f"the saved goal {goal} is not the edited one {turned}")
        console.check("step 8")
    mb.remove(downloads)
    print(f"all 8 steps as expected in {time.monotonic() - started:.1f} s")


if __name__ == "__main__":
    mb.run_test(main)
