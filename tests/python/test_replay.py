"""The 3D replay page (`cargo xtask replay`, results/<run>.html) in a real headless Chromium.

`cargo xtask test` installs Debian's chromium and chromium-driver when missing and writes the page of an
8 s closed-loop run (hover 3 s, then +x at 0.3 m/s) to ACTS_REPLAY_PAGE. Selenium drives the browser
through the W3C WebDriver protocol with Debian's chromedriver (no driver download): the standard way
to script a browser, and it reads the browser's console log. WebGL renders on the CPU through
SwiftShader, as on a CI machine without a GPU.

Checks: no console errors and nothing fetched (the page is self-contained); the canvas at three times
set through the slider is not blank and the three frames differ; the slider moves the payload (the
position the page states and, with the camera fixed, its pixel); play advances time, pause stops it.
"""

import json
import os
import pathlib
import time

import numpy as np
import pytest
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.support.ui import WebDriverWait

from conftest import env_path

CHROMIUM = os.environ.get("ACTS_CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("ACTS_CHROMEDRIVER", "/usr/bin/chromedriver")
# Run times (s) of the three frames compared: hover, early in the move, later in the move.
TIMES = (1.0, 4.5, 8.0)

# The canvas scaled into a 2D canvas and read back: what the scene drew, without the HTML overlays.
CANVAS_PIXELS = """
const gl = document.querySelector('canvas');
const c = document.createElement('canvas');
c.width = 256; c.height = 192;
const ctx = c.getContext('2d');
ctx.drawImage(gl, 0, 0, c.width, c.height);
return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
"""


def replay_page():
    return env_path("ACTS_REPLAY_PAGE", pathlib.Path.is_file, "file", "run the suite through `cargo xtask test`")


@pytest.fixture(scope="module")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in (
        "--headless=new",
        "--no-sandbox",  # CI runs as root
        "--disable-dev-shm-usage",
        "--use-gl=angle",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--window-size=1024,768",
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=options)
    driver.set_script_timeout(30)
    try:
        driver.get(replay_page().resolve().as_uri())
        WebDriverWait(driver, 30).until(lambda d: d.execute_script("return document.body.dataset.ready") == "true")
        yield driver
    finally:
        driver.quit()


def errors(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def frame_times(driver):
    return json.loads(driver.execute_script("return document.getElementById('replay-data').textContent"))["frames"]["t"]


def seek(driver, k):
    """Moves the slider to frame k as a user's drag does (an input event) and waits for that frame drawn."""
    driver.execute_script(
        "const s = document.getElementById('slider'); s.value = arguments[0];"
        "s.dispatchEvent(new Event('input', {bubbles: true}));",
        k,
    )
    WebDriverWait(driver, 10).until(lambda d: d.execute_script("return document.body.dataset.frame") == str(k))


def nearest(times, t):
    return min(range(len(times)), key=lambda k: abs(times[k] - t))


def grey(driver):
    rgba = np.array(driver.execute_script(CANVAS_PIXELS), dtype=float).reshape(-1, 4)
    return rgba[:, :3].mean(axis=1)


def payload(driver):
    body = driver.execute_script("return Object.assign({}, document.body.dataset)")
    position = [float(v) for v in body["payload"].split(",")]
    screen = [float(v) for v in body["payloadScreen"].split(",")]
    return position, screen, float(body["time"])


def test_page_loads_self_contained_without_errors(browser):
    assert errors(browser) == []
    assert browser.execute_script("return !!document.querySelector('canvas').getContext('webgl2')")
    # Everything is inlined: the browser fetched nothing besides the page itself.
    assert browser.execute_script("return performance.getEntriesByType('resource').length") == 0
    legend = browser.find_element("id", "legend").text
    assert "cable tension (N)" in legend and "10 N" in legend
    state = browser.find_element("id", "state").text
    assert "translation blocked" in state and "haptic force" in state


def test_frames_at_three_times_are_drawn_and_differ(browser):
    times = frame_times(browser)
    assert times[-1] == pytest.approx(TIMES[-1], abs=0.01)
    frames = []
    positions = []
    for t in TIMES:
        k = nearest(times, t)
        seek(browser, k)
        frames.append(grey(browser))
        positions.append(payload(browser)[0])
        shown = browser.find_element("id", "time-value").text
        assert shown.startswith(f"{times[k]:.2f} s"), shown
    for t, image in zip(TIMES, frames):
        # Blank (one colour) would be 0; the ground, obstacles and bodies give tens of grey levels.
        assert image.std() > 10, f"frame at {t} s is blank (grey std {image.std():.1f})"
    for a in range(3):
        for b in range(a + 1, 3):
            changed = np.mean(np.abs(frames[a] - frames[b]) > 8)
            assert changed > 0.01, f"frames at {TIMES[a]} s and {TIMES[b]} s are alike ({changed:.2%} pixels differ)"
    # The run: hover until 3 s, then +x at 0.3 m/s (the page states the payload's position, m).
    assert abs(positions[1][0] - positions[0][0]) < 0.5
    assert positions[2][0] - positions[0][0] > 1.0
    assert errors(browser) == []


def test_slider_moves_the_payload_on_screen_with_the_camera_fixed(browser):
    times = frame_times(browser)
    browser.find_element("id", "follow").click()  # the camera stays where it is
    try:
        seek(browser, nearest(times, TIMES[0]))
        _, before, _ = payload(browser)
        seek(browser, nearest(times, TIMES[2]))
        _, after, _ = payload(browser)
    finally:
        browser.find_element("id", "follow").click()
    moved = np.hypot(after[0] - before[0], after[1] - before[1])
    assert moved > 20, f"the payload moved {moved:.1f} px on screen for 1.5 m"


def test_play_advances_time_and_pause_stops_it(browser):
    seek(browser, 0)
    button = browser.find_element("id", "play")
    button.click()
    WebDriverWait(browser, 10).until(lambda d: d.execute_script("return document.body.dataset.playing") == "true")
    time.sleep(1.5)
    _, _, t_playing = payload(browser)
    button.click()
    WebDriverWait(browser, 10).until(lambda d: d.execute_script("return document.body.dataset.playing") == "false")
    _, _, t_paused = payload(browser)
    time.sleep(0.5)
    _, _, t_later = payload(browser)
    # Real time pacing: 1.5 s of wall clock shows about 1.5 s of the run (SwiftShader may drop frames).
    assert t_playing > 0.5, t_playing
    assert t_later == t_paused
    assert errors(browser) == []
