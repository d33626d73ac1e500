"""The JSON API of hapf serve, through Starlette's test client: every endpoint, every bad input."""

from __future__ import annotations

import base64
import concurrent.futures
import io
import time

import numpy as np
import pytest

pytest.importorskip("starlette")
pytest.importorskip("httpx")

from starlette.testclient import TestClient

import hapf
from hapf.maps.builtin import builtin_map
from hapf.web import api, create_app, is_local


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(create_app(), raise_server_exceptions=False)


def _png(occ: np.ndarray) -> str:
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(np.where(occ, 0, 255).astype(np.uint8)).save(buffer, format="PNG")
    return base64.b64encode(buffer.getvalue()).decode()


def _error(response, status: int, *words: str) -> None:
    assert response.status_code == status, response.text
    message = response.json()["error"]
    for word in words:
        assert word in message, message


def test_the_page_and_its_files_are_served(client):
    page = client.get("/")
    assert page.status_code == 200 and "hapf playground" in page.text
    assert client.get("/static/app.js").status_code == 200
    assert client.get("/static/style.css").status_code == 200
    assert "http" not in page.text.replace("http-equiv", "")  # nothing fetched from outside


def test_maps_lists_the_paper_trap_and_scenario_maps(client):
    info = client.get("/api/maps").json()
    names = [m["name"] for m in info["maps"]]
    assert {"map1", "map2", "u_trap", "trap:cup", "scenario:map1_walkers"} <= set(names)
    assert "hybrid" in info["methods"] and "apf+virtual_obstacle" in info["methods"]
    assert info["max_cells"] == api.MAX_CELLS and info["max_body_bytes"] == api.MAX_BODY_BYTES
    detail = client.get("/api/maps/map2").json()
    grid, start, goal = builtin_map("map2")
    occ = np.frombuffer(base64.b64decode(detail["occupancy"]), np.uint8).reshape(grid.shape)
    np.testing.assert_array_equal(occ != 0, np.asarray(grid.occupancy))
    assert detail["start"] == list(start) and detail["goal"] == list(goal)
    _error(client.get("/api/maps/nowhere"), 404, "nowhere")
    _error(client.get("/api/maps/upload:nope"), 404, "nope")


def test_plan_returns_what_hapf_plan_returns(client):
    body = {"map": "map2", "method": "hybrid", "expanded": True}
    sent = time.perf_counter()
    r = client.post("/api/plan", json=body).json()
    round_trip_ms = (time.perf_counter() - sent) * 1000.0
    grid, start, goal = builtin_map("map2")
    want = hapf.plan(grid, start, goal, method="hybrid")
    assert r["status"] == "REACHED"
    np.testing.assert_array_equal(np.array(r["path"]), np.asarray(want.path))
    np.testing.assert_allclose(np.array(r["path_xy"]), want.path_xy)
    assert r["metrics"]["length"] == pytest.approx(want.result.metrics.length)
    assert r["expansions"] == want.result.expansions
    assert 0.0 < r["time_ms"] <= round_trip_ms  # the planner's time lies within the request's
    bits = np.unpackbits(np.frombuffer(base64.b64decode(r["expanded"]), np.uint8))
    assert bits[: grid.rows * grid.cols].sum() == want.result.expansions
    apf = client.post("/api/plan", json={"map": "map2", "method": "apf"}).json()
    assert apf["status"] in ("OSCILLATION", "LOCAL_MINIMUM")
    assert apf["iterations"] > 0 and len(apf["stop_point"]) == 2


def test_an_edited_occupancy_changes_the_plan(client):
    grid, _, _ = builtin_map("open")
    plain = client.post("/api/plan", json={"map": "open", "method": "astar"}).json()
    occ = np.asarray(grid.occupancy).astype(np.uint8).copy()
    occ[:95, 74:77] = 1  # a wall across the map with a gap at the bottom
    edited = client.post("/api/plan", json={
        "map": "open", "method": "astar",
        "occupancy": base64.b64encode(occ.tobytes()).decode()}).json()
    assert edited["status"] == "REACHED"
    assert edited["metrics"]["length"] > plain["metrics"]["length"]
    assert not any(occ[r, c] for r, c in np.array(edited["path"], dtype=int))


@pytest.mark.parametrize("body, words", [
    ({"map": "map1", "start": [400, 0]}, ["start", "off"]),
    ({"map": "map1", "goal": [-1, 5]}, ["goal", "off"]),
    ({"map": "map1", "start": [1.5, 2]}, ["start", "integers"]),
    ({"map": "map1", "start": "3,4"}, ["start"]),
    ({"map": "map1", "method": "dijkstra"}, ["method", "dijkstra"]),
    ({"map": "map1", "params": {"potential_weight": -1}}, ["potential_weight"]),
    ({"map": "map1", "params": {"no_such": 1}}, ["no_such"]),
    ({"map": "map1", "params": {"cost_model": "cheap"}}, ["cost_model"]),
    ({"map": "map1", "params": {"step": [1]}}, ["step"]),
    ({"map": "map1", "params": "fast"}, ["params"]),
    ({"map": "map1", "params": {"time_limit": 1e9}}, ["time_limit"]),
    ({"map": "map1", "occupancy": "!!"}, ["occupancy", "base64"]),
    ({"map": "map1", "occupancy": base64.b64encode(b"\0" * 10).decode()}, ["occupancy", "bytes"]),
    ({"map": "../../etc/passwd"}, ["unknown map"]),
    ({"map": "map1", "upload": "x"}, ["exactly one"]),
    ({}, ["exactly one"]),
    ({"map": "map1", "colour": "red"}, ["colour"]),
    ({"map": "map1", "expanded": "yes"}, ["expanded"]),
])
def test_bad_plan_requests_are_4xx_naming_the_problem(client, body, words):
    response = client.post("/api/plan", json=body)
    assert 400 <= response.status_code < 500, response.text
    _error(response, response.status_code, *words)


def test_malformed_bodies(client):
    _error(client.post("/api/plan", content=b"{not json"), 400, "JSON")
    _error(client.post("/api/plan", content=b""), 400, "body")
    _error(client.post("/api/plan", json=[1, 2]), 400, "object")
    big = b'{"map": "map1", "pad": "' + b"x" * (api.MAX_BODY_BYTES + 10) + b'"}'
    _error(client.post("/api/plan", content=big), 413, "limit")
    assert client.get("/api/plan").status_code == 405
    assert client.get("/api/nothing").status_code == 404


def test_fields_are_pngs_with_their_scale_in_the_headers(client):
    from PIL import Image

    for which in ("total", "repulsive", "attractive", "navigation"):
        response = client.post("/api/fields", json={"map": "map1", "field": which})
        assert response.status_code == 200, response.text
        assert response.headers["content-type"] == "image/png"
        image = Image.open(io.BytesIO(response.content))
        assert image.size == (600, 400)
        lo, hi = float(response.headers["X-Field-Min"]), float(response.headers["X-Field-Max"])
        assert lo <= hi and response.headers["X-Field-Colormap"] == "viridis"
    grid, _, goal = builtin_map("map1")
    fields = hapf.compute_fields(np.asarray(grid.occupancy), goal, hapf.FieldParams.paper_table2())
    response = client.post("/api/fields", json={"map": "map1", "field": "attractive"})
    assert float(response.headers["X-Field-Min"]) == float(np.min(fields.attractive))
    _error(client.post("/api/fields", json={"map": "map1", "field": "magnetic"}), 400, "field")
    _error(client.post("/api/fields", json={"map": "map1", "goal": [0, 600]}), 400, "goal")
    _error(client.post("/api/fields", json={"map": "map1", "params": {"repulsive_gain": -2}}),
           400, "repulsive_gain")


def test_uploads_of_images_and_ros_yaml(client):
    occ = np.zeros((40, 60), bool)
    occ[10:30, 30] = True
    r = client.post("/api/upload", json={"image": _png(occ)}).json()
    assert (r["rows"], r["cols"]) == (40, 60)
    plan = client.post("/api/plan", json={"upload": r["upload"], "start": [20, 5],
                                         "goal": [20, 55], "method": "hybrid"}).json()
    assert plan["status"] == "REACHED"
    yaml_text = ("image: /etc/passwd\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n"
                 "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    ros = client.post("/api/upload", json={"image": _png(occ), "yaml": yaml_text}).json()
    assert ros["resolution"] == 0.05 and ros["origin"] == [-1.0, 2.0]
    detail = client.get(f"/api/maps/upload:{ros['upload']}").json()
    assert np.frombuffer(base64.b64decode(detail["occupancy"]), np.uint8).sum() == occ.sum()
    plan = client.post("/api/plan", json={"upload": ros["upload"], "start": [20, 5],
                                         "goal": [20, 55]}).json()
    assert plan["path_xy"][0] == pytest.approx([-1.0 + 5.5 * 0.05, 2.0 + (40 - 20 - 0.5) * 0.05])
    _error(client.post("/api/upload", json={"image": "not base64!"}), 400, "base64")
    _error(client.post("/api/upload", json={"image": base64.b64encode(b"GIF8garbage").decode()}),
           400, "image")
    _error(client.post("/api/upload", json={"image": _png(occ), "yaml": "resolution: [\n"}),
           400, "YAML")
    _error(client.post("/api/upload", json={"image": _png(occ), "yaml": "resolution: 0.05\n"}),
           400, "missing")
    _error(client.post("/api/upload", json={"image": _png(occ), "path": "/tmp/x"}), 400, "path")
    _error(client.post("/api/plan", json={"upload": "feedface"}), 404, "feedface")


def test_an_oversized_image_is_refused_by_its_cell_count(client):
    from PIL import Image

    buffer = io.BytesIO()
    Image.new("L", (2100, 2000), 255).save(buffer, format="PNG")  # 4.2 M cells, a small file
    body = {"image": base64.b64encode(buffer.getvalue()).decode()}
    _error(client.post("/api/upload", json=body), 413, "limit")


def test_simulate_returns_frames_to_the_end(client):
    r = client.post("/api/simulate", json={"scenario": "scenario:corridor_oncoming",
                                           "method": "hybrid+apf"}).json()
    # The same episode as the simulator's own run of the shipped scenario.
    from hapf import sim
    from hapf.sim.study import SHIPPED

    direct = sim.run_episode(sim.load_scenario(SHIPPED / "corridor_oncoming.yaml"), "hybrid+apf")
    assert r["status"] == direct.status
    assert r["metrics"]["steps"] == direct.metrics["steps"]
    assert r["frames"][0]["step"] == 0 and r["frames"][-1]["step"] == r["metrics"]["steps"]
    assert all("obstacles" in f for f in r["frames"])
    assert any(f.get("plan") for f in r["frames"])
    _error(client.post("/api/simulate", json={"scenario": "nowhere"}), 400, "scenario")
    _error(client.post("/api/simulate", json={"scenario": "scenario:corridor_oncoming",
                                              "method": "teleport"}), 400, "method")
    _error(client.post("/api/simulate", json={"scenario": "scenario:corridor_oncoming",
                                              "seed": -3}), 400, "seed")


def test_concurrent_requests_are_all_served(client):
    bodies = [{"map": name, "method": method} for name in ("map1", "map2")
              for method in ("hybrid", "astar", "navfn", "apf")]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        responses = list(pool.map(lambda b: client.post("/api/plan", json=b), bodies))
    assert all(r.status_code == 200 for r in responses)


def test_only_loopback_is_local():
    assert is_local("127.0.0.1") and is_local("localhost") and is_local("::1")
    assert not is_local("0.0.0.0") and not is_local("192.168.1.4")
    with pytest.raises(ValueError, match="allow-remote"):
        hapf.web.serve("0.0.0.0", 1)
