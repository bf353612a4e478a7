"""The viewer in a real headless browser (Debian's /usr/bin/chromium through
Playwright's Python API; never ``playwright install``).

One browser and one viewer server for the module. With CI=true a browser
that is missing or cannot start FAILS these tests; locally they skip only when
chromium is not installed.
"""

import os
import time
from pathlib import Path

import numpy as np
import pytest

from suspkit.hardpoints import load_corner
from suspkit.web import headless

CHROMIUM = Path(headless.CHROMIUM)
VIEWPORT = {"width": 1280, "height": 800}
RENDER_HW = (480, 640)
FRONT = "hardpoints/ecoprt_front.toml"
IN_CI = os.environ.get("CI", "").lower() == "true"


def wait_for(predicate, timeout_s: float, what: str, poll_s: float = 0.05):
    """Poll ``predicate`` until it returns something other than None or False;
    fail after ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value is not None and value is not False:
            return value
        time.sleep(poll_s)
    pytest.fail(f"timed out after {timeout_s} s waiting for {what}")


def picture_stats(image: np.ndarray) -> dict:
    """Colour count, share of non-background pixels and of dark (tire, joint) pixels."""
    rgb = image[..., :3].reshape(-1, 3).astype(int)
    values, counts = np.unique(rgb // 4, axis=0, return_counts=True)
    background = values[np.argmax(counts)] * 4
    off = np.abs(rgb - background).sum(axis=1) > 24
    return {"colours": len(values), "non_background": off.mean(),
            "dark": (rgb.max(axis=1) < 70).mean()}


def assert_shows_linkage(image: np.ndarray) -> None:
    stats = picture_stats(image)
    assert stats["colours"] > 50, stats
    assert stats["non_background"] > 0.01, stats
    assert stats["dark"] > 0.002, stats   # tires and chassis joints are drawn


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.exists():
        message = f"{CHROMIUM} not installed (apt-get install chromium)"
        if IN_CI:
            pytest.fail(message)
        pytest.skip(message)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        try:
            instance = p.chromium.launch(executable_path=str(CHROMIUM), headless=True,
                                         args=headless.CHROMIUM_ARGS)
        except Exception as err:  # a present browser that cannot start is a failure
            pytest.fail(f"chromium does not start: {err}")
        yield instance
        instance.close()


@pytest.fixture(scope="module")
def viewer():
    from suspkit.web.app import Viewer
    from suspkit.web.export import free_port
    from suspkit.web.model import AxleModel

    app = Viewer([AxleModel(load_corner(FRONT), "front")], "EcoPRT front", host="127.0.0.1",
                 port=free_port())
    yield app
    app.stop()


def wait_for_canvas(page) -> None:
    """viser fades the canvas in; wait until it is fully shown."""
    page.wait_for_function(headless.CANVAS_SHOWN_JS, timeout=30_000)


@pytest.fixture(scope="module")
def page(browser, viewer):
    page = browser.new_page(viewport=VIEWPORT)
    page.goto(f"http://127.0.0.1:{viewer.server.get_port()}")
    wait_for(lambda: len(viewer.server.get_clients()) > 0 or None, 20.0, "the page to connect")
    wait_for_canvas(page)
    yield page
    page.close()


def client_of(viewer):
    return next(iter(viewer.server.get_clients().values()))


def render(viewer) -> np.ndarray:
    return client_of(viewer).get_render(*RENDER_HW, transport_format="png", timeout=30.0)


def render_when_drawn(viewer, timeout_s: float = 25.0) -> np.ndarray:
    """The first browser render that shows the linkage (the first frame takes seconds)."""
    def drawn():
        image = render(viewer)
        stats = picture_stats(image)
        return image if stats["non_background"] > 0.01 and stats["dark"] > 0.002 else None
    return wait_for(drawn, timeout_s, "a rendered frame showing the linkage", poll_s=0.3)


def slider_box(page, label_text: str):
    """The number box of the viser slider labelled ``label_text``."""
    label = page.locator("label", has_text=label_text).first
    row = label.locator("xpath=ancestor::div[.//input[not(@type='hidden')]][1]")
    return row.locator('input:not([type="hidden"])').first


def test_page_connects_and_canvas_shows_the_axle(page, viewer):
    assert len(viewer.server.get_clients()) == 1
    assert_shows_linkage(render_when_drawn(viewer))
    assert page.get_by_text("RC front: height 81.0 mm").count() == 1


def test_travel_slider_moves_state_readouts_and_picture(page, viewer):
    before = render_when_drawn(viewer)
    count = viewer.update_count
    box = slider_box(page, "Bump travel (mm)")
    box.fill("40")
    box.press("Enter")
    wait_for(lambda: viewer.update_count > count and viewer.states[0].travel_mm == 40.0, 10.0,
             "the slider event to reach Python")
    state = viewer.states[0]
    design_z = viewer.axles[0].left_corner.points["lca_outer"][2]
    assert state.left.points_mm["lca_outer"][2] > design_z + 30.0
    camber = f"{state.readouts['camber_deg_left']:.3f}"
    assert camber != "-0.000"
    wait_for(lambda: page.get_by_text(camber).count() > 0 or None, 10.0, "the camber readout")
    page.get_by_text("travel +40.0 mm").wait_for(timeout=10_000)

    def changed():
        after = render(viewer)
        return np.abs(after.astype(int) - before.astype(int)).max(axis=2).mean() > 0.5
    wait_for(changed, 15.0, "the picture to change", poll_s=0.3)
    assert viewer.last_update_ms < 200.0


def test_camera_buttons_move_the_browser_camera(page, viewer):
    client = client_of(viewer)
    page.get_by_role("button", name="Front").click()
    wait_for(lambda: abs(client.camera.position[1] - client.camera.look_at[1]) < 1e-3
             and client.camera.position[0] > client.camera.look_at[0] + 0.5, 10.0,
             "the camera to reach the front preset")


def test_hardpoint_typed_in_the_browser_resolves_updates_curves_and_saves(page, viewer,
                                                                          tmp_path):
    option = "front: uca_outer"
    viewer.point_dropdown.value = option
    before = viewer.axles[0].left_corner.points["uca_outer"].copy()
    camber_curve = viewer._sweeps[0].columns["camber_deg"].copy()
    state_before = viewer.states[0]
    page.get_by_text("Hardpoints", exact=True).click()
    label = page.locator("label", has_text="Position (mm)").first
    row = label.locator("xpath=ancestor::div[count(.//input[not(@type='hidden')]) >= 3][1]")
    z_box = row.locator('input:not([type="hidden"])').nth(2)
    wait_for(lambda: z_box.input_value() == f"{before[2]:g}" or None, 10.0,
             "the selected point in the position field")
    z_box.fill(f"{before[2] + 12.0:g}")
    z_box.press("Enter")
    wait_for(lambda: viewer.axles[0].left_corner.points["uca_outer"][2] == before[2] + 12.0
             or None, 10.0, "the edit to reach Python")
    moved = viewer.axles[0].left_corner.points["uca_outer"]
    np.testing.assert_array_equal(moved[:2], before[:2])
    np.testing.assert_array_equal(viewer.axles[0].right_corner.points["uca_outer"],
                                  moved * [1.0, -1.0, 1.0])
    assert np.abs(viewer._sweeps[0].columns["camber_deg"] - camber_curve).max() > 0.05
    assert viewer.states[0].travel_mm == state_before.travel_mm
    assert viewer.states[0].left.points_mm["uca_outer"][2] > \
        state_before.left.points_mm["uca_outer"][2] + 5.0
    saved = tmp_path / "edited.toml"
    viewer.save_path.value = str(saved)
    page.get_by_role("button", name="Save hardpoint file").click()
    wait_for(lambda: saved.exists() or None, 10.0, "the saved hardpoint file")
    wait_for(lambda: page.get_by_text(f"Saved {saved}").count() > 0 or None, 10.0,
             "the saved message")
    np.testing.assert_allclose(load_corner(saved).points["uca_outer"], moved, atol=1e-6)
    assert viewer.edit_point(option, tuple(before))


def test_play_loops_the_travel_slider(page, viewer):
    count = viewer.update_count
    page.locator("label", has_text="Play bump sweep").first.click()
    try:
        wait_for(lambda: viewer.update_count >= count + 5 or None, 10.0, "played frames")
    finally:
        viewer.play_checkbox.value = False
    wait_for(lambda: viewer._play_thread is None or None, 5.0, "the play loop to stop")
    assert viewer.travel_slider.value == viewer.states[0].travel_mm


def test_infeasible_hardpoint_shows_message_and_keeps_last_state(page, viewer):
    option = "front: tie_rod_outer"
    corner_before = viewer.axles[0].left_corner
    state_before = viewer.states[0]
    inner = corner_before.points["tie_rod_inner"]
    assert not viewer.edit_point(option, tuple(inner))  # zero-length tie rod
    page.get_by_text("Hardpoint not accepted").wait_for(timeout=10_000)
    assert viewer.axles[0].left_corner is corner_before
    assert viewer.states[0] is state_before
    assert not viewer.set_state(travel_mm=400.0)   # beyond the linkage's reach
    page.get_by_text("Cannot reach this state").wait_for(timeout=10_000)
    assert viewer.states[0] is state_before


def test_exported_html_renders_without_a_server(browser, tmp_path):
    from suspkit.web.export import write_export
    from suspkit.web.model import AxleModel

    path = write_export(tmp_path / "anim.html", [AxleModel(load_corner(FRONT), "front")],
                        np.linspace(-50.0, 50.0, 11))
    page = browser.new_page(viewport=VIEWPORT)
    try:
        page.goto(path.resolve().as_uri())
        wait_for_canvas(page)

        def drawn():
            # the page's screenshot of the canvas's box: a locator screenshot first
            # waits for the element to be "stable", which a loaded machine's
            # software WebGL redrawing it did not give within the timeout
            box = page.locator("canvas").first.bounding_box()
            shot = page.screenshot(clip=box, timeout=30_000)
            image = _decode_png(shot)
            image[:170, :330] = image[-1, -1]   # the software-WebGL notice
            stats = picture_stats(image)
            return image if stats["dark"] > 0.002 else None
        assert_shows_linkage(wait_for(drawn, 60.0, "the exported scene to render", poll_s=0.5))
    finally:
        page.close()


def _decode_png(data: bytes) -> np.ndarray:
    import io

    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB")).copy()
