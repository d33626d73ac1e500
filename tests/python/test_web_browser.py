"""hapf serve in a real browser: Debian's chromium, driven by selenium through chromedriver.

Starts ``hapf serve`` as a user would (a subprocess on a free port), loads the page,
plans on map 2 with APF and the hybrid, drags the start, draws a wall across the
hybrid's path and checks that the path changes to go around it, then saves a
screenshot to build/playground.png. Skipped only where chromium or chromedriver is
missing (the bootstrap installs both).
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

selenium = pytest.importorskip("selenium")
pytest.importorskip("uvicorn")

from selenium import webdriver  # noqa: E402
from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import Select, WebDriverWait  # noqa: E402

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
ROOT = Path(__file__).resolve().parents[2]

# In CI (where the bootstrap installs both) a missing browser fails the test instead.
pytestmark = pytest.mark.skipif(not (CHROMIUM and DRIVER) and not os.environ.get("CI"),
                                reason="needs Debian's chromium and chromium-driver")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server():
    port = _free_port()
    proc = subprocess.Popen([sys.executable, "-m", "hapf", "serve", "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}/"
    for _ in range(200):
        try:
            urllib.request.urlopen(url + "api/maps", timeout=1).read()
            break
        except OSError:
            if proc.poll() is not None:
                raise RuntimeError(proc.stdout.read().decode()) from None
            time.sleep(0.1)
    else:
        proc.kill()
        raise RuntimeError("hapf serve did not start")
    yield url
    proc.terminate()
    proc.wait(10)


@pytest.fixture(scope="module")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1500,1150"):
        options.add_argument(arg)
    driver = webdriver.Chrome(service=webdriver.ChromeService(executable_path=DRIVER),
                              options=options)
    yield driver
    driver.quit()


def _status(driver, which: str, unlike: str | None = None, timeout: float = 20) -> str:
    """The status in panel ``which`` once a plan has answered (and differs from ``unlike``)."""
    def ready(d):
        text = d.find_element(By.ID, f"status-{which}").text
        return text if text not in ("-", "", unlike) else False
    return WebDriverWait(driver, timeout).until(ready)


def _idle(driver) -> None:
    WebDriverWait(driver, 20).until(lambda d: d.execute_script(
        "return !state.inflight && !state.queued"))


def _path(driver) -> list[list[float]]:
    return driver.execute_script("return state.results.a ? state.results.a.path : []")


def _to_cell(driver, canvas, row: float, col: float, chain: ActionChains) -> ActionChains:
    """Moves the mouse to the centre of cell (row, col) of ``canvas``."""
    scale = driver.execute_script("return state.scale")
    width, height = canvas.size["width"], canvas.size["height"]
    return chain.move_to_element_with_offset(canvas, (col + 0.5) * scale - width / 2,
                                             (row + 0.5) * scale - height / 2)


def test_the_page_plans_compares_and_replans_around_a_drawn_wall(server, browser):
    browser.get(server)
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return state.map !== null"))
    Select(browser.find_element(By.ID, "map-select")).select_by_value("map2")
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return state.map.name") == "map2")
    _idle(browser)

    # APF stops in map 2's trap; the hybrid reaches the goal.
    Select(browser.find_element(By.ID, "method-a")).select_by_value("apf")
    assert _status(browser, "a", unlike="REACHED") in ("OSCILLATION", "LOCAL_MINIMUM")
    _idle(browser)
    before = browser.find_element(By.ID, "status-a").text
    Select(browser.find_element(By.ID, "method-a")).select_by_value("hybrid")
    assert _status(browser, "a", unlike=before) == "REACHED"
    _idle(browser)

    # Side by side: B runs APF on the same map.
    browser.find_element(By.ID, "compare").click()
    Select(browser.find_element(By.ID, "method-b")).select_by_value("apf")
    _idle(browser)
    assert _status(browser, "b") in ("OSCILLATION", "LOCAL_MINIMUM")
    assert "length" in browser.find_element(By.ID, "metrics-b").text
    browser.find_element(By.ID, "compare").click()
    _idle(browser)

    # Place the start: drag it 15 rows down; the plan follows.
    canvas = browser.find_element(By.ID, "canvas-a")
    start = browser.execute_script("return state.start")
    chain = _to_cell(browser, canvas, start[0], start[1], ActionChains(browser)).click_and_hold()
    _to_cell(browser, canvas, start[0] + 15, start[1], chain).release().perform()
    _idle(browser)
    moved = browser.execute_script("return state.start")
    # The mouse lands on a pixel: within a cell of the target.
    assert abs(moved[0] - (start[0] + 15)) <= 1 and abs(moved[1] - start[1]) <= 1
    path = _path(browser)
    assert path[0] == moved
    assert browser.find_element(By.ID, "status-a").text == "REACHED"
    coords = browser.find_element(By.ID, "coords").text
    assert "row" in coords and " m" in coords

    # A wall across the hybrid's path, drawn with the mouse: the new path goes around it.
    rows, cols = browser.execute_script("return [state.map.rows, state.map.cols]")
    r, c = path[len(path) // 2]
    brush = browser.find_element(By.ID, "brush")
    brush.clear()
    brush.send_keys("4")
    top, bottom = max(0, int(r) - 40), min(rows - 1, int(r) + 40)
    chain = _to_cell(browser, canvas, top, c, ActionChains(browser)).click_and_hold()
    for row in range(top, bottom + 1, 4):
        chain = _to_cell(browser, canvas, row, c, chain)
    chain.release().perform()
    _idle(browser)
    WebDriverWait(browser, 20).until(lambda d: _path(d) != path)
    new_path = _path(browser)
    assert browser.find_element(By.ID, "status-a").text == "REACHED"
    occ = browser.execute_script("return Array.from(state.occ)")
    assert all(occ[int(pr) * cols + int(pc)] == 0 for pr, pc in new_path)
    assert sum(occ[row * cols + int(c)] for row in range(top, bottom + 1)) == bottom - top + 1

    # The field heatmap, then the screenshot.
    Select(browser.find_element(By.ID, "field-select")).select_by_value("total")
    WebDriverWait(browser, 20).until(
        lambda d: "viridis" in d.find_element(By.ID, "field-scale").text)
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return state.field !== null"))
    browser.execute_script("window.scrollTo(0, 0)")
    out = ROOT / "build"
    out.mkdir(exist_ok=True)
    assert browser.save_screenshot(str(out / "playground.png"))


def test_the_page_plays_a_dynamic_scenario(server, browser):
    browser.get(server)
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return state.map !== null"))
    Select(browser.find_element(By.ID, "sim-scenario")).select_by_value("corridor_oncoming")
    browser.find_element(By.ID, "sim-run").click()
    WebDriverWait(browser, 60).until(lambda d: d.execute_script("return state.sim !== null"))
    browser.find_element(By.ID, "sim-pause").click()
    frame = browser.execute_script("return state.simFrame")
    browser.find_element(By.ID, "sim-step").click()
    assert browser.execute_script("return state.simFrame") == frame + 1
    browser.find_element(By.ID, "sim-play").click()
    final = WebDriverWait(browser, 120).until(
        lambda d: d.find_element(By.ID, "sim-status").text
        if d.execute_script("return state.simFrame === state.sim.frames.length - 1") else False)
    assert final == browser.execute_script("return state.sim.status")
    assert "t = " in browser.find_element(By.ID, "sim-time").text
