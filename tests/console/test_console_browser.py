"""The console in a real headless Chromium against the real stack (tests/console/conftest.py).

Chromium resolves no host but 127.0.0.1 (``--host-resolver-rules``), so every flow here
also shows that the console works air-gapped."""

from __future__ import annotations

import hashlib
import io
import re
import time
from pathlib import Path
from typing import Any
from urllib.parse import unquote

from PIL import Image
from playwright.sync_api import Page, expect

from services.decomposition.models import PAPER_EXAMPLE
from tests.conftest import READ_KEY, WRITE_KEY
from tests.console.conftest import ConsoleStack, browser

UNLABELLED_CONTROLS = """() => [...document.querySelectorAll("main input, main select, main textarea")]
  .filter((el) => el.type !== "hidden")
  .filter((el) => !(el.labels && el.labels.length))
  .filter((el) => !el.getAttribute("aria-label") && !el.getAttribute("aria-labelledby"))
  .map((el) => el.outerHTML)"""


def open_console(chromium: Any, stack: ConsoleStack, key: str | None = None, scope: str = "read") -> Page:
    page: Page = chromium.new_page()
    if key is not None:
        browser.with_key(page, key, scope)
    return page


def assert_every_control_labelled(page: Page) -> None:
    assert page.evaluate(UNLABELLED_CONTROLS) == [], "form controls without a label"


def wait_view(page: Page, ready: str, timeout: float = 120_000) -> None:
    """Wait until ``ready`` shows, or fail with the problem the page shows instead."""
    page.wait_for_selector(f"{ready}, main .problem", timeout=timeout)
    problem = page.locator("main .problem")
    assert problem.count() == 0, problem.first.inner_text()


def configure(page: Page) -> None:
    """Press Configure; wait for the answer (a decision, or a problem shown as such)."""
    page.get_by_role("button", name="Configure", exact=True).click()
    wait_view(page, "#decision", timeout=180_000)


def shot(page: Page, directory: Path, name: str, *, full_page: bool = True) -> None:
    page.screenshot(path=str(directory / f"{name}.png"), full_page=full_page)


def test_the_key_is_entered_with_the_keyboard_and_every_view_is_labelled(
    console_stack: ConsoleStack, chromium: Any, shots: Path
) -> None:
    page = open_console(chromium, console_stack)
    page.goto(console_stack.console)
    key = page.get_by_label("API key", exact=True)
    expect(key).to_be_focused()
    assert key.get_attribute("type") == "password"
    assert_every_control_labelled(page)
    shot(page, shots, "key")
    page.keyboard.type("not-a-key")
    page.keyboard.press("Enter")
    expect(page.get_by_role("alert")).to_contain_text("Not accepted")
    expect(key).to_be_focused()
    key.fill("")
    page.keyboard.type(WRITE_KEY)
    page.keyboard.press("Enter")
    expect(page.locator("#task-form")).to_be_visible()
    expect(page.locator("#scope-badge")).to_have_text("write key")
    assert page.evaluate("sessionStorage.getItem('ikg.apiKey')") == WRITE_KEY
    assert_every_control_labelled(page)

    # The skip link is the first stop of the page and jumps to the content; after it the
    # views, in order.
    skip = page.get_by_role("link", name="Skip to content")
    first = "document.querySelector('a[href], button, input, select, textarea')"
    assert page.evaluate(f"{first} === document.querySelector('.skip-link')")
    skip.focus()
    expect(skip).to_be_in_viewport()
    page.keyboard.press("Enter")
    expect(page.locator("main")).to_be_focused()
    expect(page).to_have_url(re.compile(r"#/task$"))  # the hash stays the view's
    skip.focus()
    reached = []
    for _ in range(7):
        page.keyboard.press("Tab")
        reached.append(page.evaluate("document.activeElement.textContent"))
    assert reached[:5] == ["Task", "Jobs", "Policies", "Graph", "Quality"], reached
    for _ in range(len(reached) - 1 - reached.index("Graph")):
        page.keyboard.press("Shift+Tab")
    assert page.evaluate("document.activeElement.textContent") == "Graph"
    page.keyboard.press("Enter")
    expect(page).to_have_url(re.compile(r"#/graph$"))
    expect(page.get_by_label("Search nodes")).to_be_focused()
    assert page.get_by_role("link", name="Graph").get_attribute("aria-current") == "page"
    views = (("jobs", "#jobs-list[aria-busy=false]"), ("policies", "#policies-list"), ("quality", "table.facts"))
    for view, ready in views:
        page.evaluate(f"location.hash = '#/{view}'")
        wait_view(page, ready)
        assert_every_control_labelled(page)
    page.close()


def test_the_graph_browser_searches_opens_and_expands(console_stack: ConsoleStack, chromium: Any, shots: Path) -> None:
    page = open_console(chromium, console_stack, READ_KEY)
    page.goto(f"{console_stack.console}#/graph")
    page.get_by_label("Search nodes").fill("UR5")
    page.get_by_label("Label").select_option("Resource")
    page.keyboard.press("Enter")
    results = page.locator("table.results")
    expect(results).to_contain_text("resource:ur5")
    shot(page, shots, "graph-search")
    results.get_by_role("link", name="UR5", exact=True).click()
    canvas = page.locator("#graph-canvas[data-render-ms]")
    expect(canvas).to_be_visible()
    first = int(canvas.get_attribute("data-nodes") or 0)
    with console_stack.api(READ_KEY) as api:
        around = api.get("/v1/nodes/resource:ur5/neighbors", params={"limit": 200}).json()
    assert first == len(around["neighbors"]) + 1
    expect(page.locator("#graph-status")).to_contain_text(f"{len(around['neighbors'])} neighbour(s) of resource:ur5")
    shot(page, shots, "graph-node")
    # Expand a neighbour from the table with the keyboard: its own neighbours join the drawing.
    row = page.locator("section[aria-label=Neighbours] tr", has_text="Multi-robot reaching")
    row.get_by_role("button", name="Expand").focus()
    page.keyboard.press("Enter")
    done = re.compile(r"neighbour\(s\) of task:multi_robot_reaching, \d+ new")
    expect(page.locator("#graph-status")).to_contain_text(done)
    assert int(canvas.get_attribute("data-nodes") or 0) > first
    expect(page.locator("aside.selected")).to_contain_text("task:multi_robot_reaching")
    page.get_by_role("link", name="Quality report").first.click()
    wait_view(page, "table.facts")
    expect(page.locator("table.facts")).to_contain_text("orphan")
    shot(page, shots, "quality")
    page.close()


def test_nothing_is_requested_from_another_host(console_stack: ConsoleStack, chromium: Any) -> None:
    page = open_console(chromium, console_stack, WRITE_KEY, "write")
    local = console_stack.server.url
    seen: list[str] = []
    outside: list[str] = []

    def guard(route: Any) -> None:
        url = route.request.url
        if url.startswith(local) or url.startswith(("data:", "blob:")):
            route.continue_()
        else:
            outside.append(url)
            route.abort()

    page.route("**/*", guard)
    page.on("request", lambda request: seen.append(request.url))
    page.goto(f"{console_stack.console}#/task")
    configure(page)
    for hash_, ready in (
        ("#/policies/policy%3Aur5x4", "#policy-metrics"),
        ("#/jobs", "#jobs-list[aria-busy=false]"),
        ("#/graph/resource%3Aur5", "#graph-canvas[data-render-ms]"),
        ("#/quality", "table.facts"),
    ):
        page.evaluate(f"location.hash = '{hash_}'")
        wait_view(page, ready)
    page.wait_for_timeout(500)
    assert outside == [], outside
    assert seen and all(u.startswith((local, "data:", "blob:")) for u in seen), seen
    assert any("/vendor/uplot-1.6.32/" in u for u in seen)
    page.close()


def sha256_of(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_the_paper_example_is_configured_its_policy_opened_and_a_job_watched_and_cancelled(
    console_stack: ConsoleStack, chromium: Any, shots: Path
) -> None:
    page = open_console(chromium, console_stack)
    page.goto(console_stack.console)
    page.get_by_label("API key", exact=True).fill(WRITE_KEY)
    page.keyboard.press("Enter")
    page.get_by_role("button", name="Use the paper's example").click()
    assert page.get_by_label("Description").input_value() == PAPER_EXAMPLE["description"]
    assert page.get_by_label("Resource 1 name").input_value() == "UR5"
    assert page.get_by_label("Resource 1 count").input_value() == "4"
    configure(page)
    with console_stack.api() as api:
        answer = api.post("/v1/configure", json=PAPER_EXAMPLE).json()
    decision = page.locator("#decision")
    subtasks = answer["decomposition"]["subtasks"]
    expect(page.locator("#subtasks tbody tr")).to_have_count(len(subtasks))
    assert page.locator("#subtasks svg.path-view").count() == len(subtasks)
    for method in {s["method"] for s in subtasks}:
        expect(page.locator(f"#subtasks .badge.method-{method}").first).to_be_visible()
    if answer["reused"]:
        assert decision.get_attribute("data-decision") == "reused"
        expect(decision).to_contain_text("reused a stored policy")
        policy_id = answer["policy_id"]
    else:  # no stored policy meets the reuse thresholds: the candidates are listed with why
        assert decision.get_attribute("data-decision") == "training-needed", answer
        expect(decision).to_contain_text("training needed")
        policy_id = decision.locator("a[href^='#/policies/']").first.inner_text()
    shot(page, shots, "task")

    decision.get_by_role("link", name=policy_id).first.click()
    wait_view(page, "#policy-metrics")
    with console_stack.api() as api:
        policy = api.get(f"/v1/policies/{policy_id}").json()
    success = f"{round(100 * policy['metrics']['success_rate'])} %"
    expect(page.locator("#policy-metrics")).to_contain_text(success)
    expect(page.locator("#policy-curve canvas, #policy-curve img").first).to_be_visible()
    expect(page.locator("#policy-episode")).to_be_visible()
    with page.expect_download() as download:
        page.get_by_role("button", name="Download artifact (SB3 zip)").click()
    assert sha256_of(Path(download.value.path())) == policy["sha256"]
    shot(page, shots, "policy")

    page.get_by_role("link", name="Jobs", exact=True).click()
    page.get_by_label("Arms").fill("2")
    page.get_by_label("Budget (timesteps)").fill("50000")
    page.get_by_role("button", name="Queue job").click()
    expect(page).to_have_url(re.compile(r"#/jobs/job"))
    job_id = unquote(page.url.rsplit("/", 1)[1])
    timesteps = page.locator("#job-timesteps")
    expect(page.locator("main")).to_have_attribute("data-state", "running", timeout=240_000)
    first = steps_shown(timesteps)
    deadline = time.monotonic() + 180
    while steps_shown(timesteps) <= max(first, 0) and time.monotonic() < deadline:
        page.wait_for_timeout(500)
    assert steps_shown(timesteps) > max(first, 0), "the job page never showed progress"
    expect(page.locator("#job-progress progress")).not_to_have_attribute("value", "0")
    shot(page, shots, "job")
    page.get_by_role("button", name="Cancel job").click()
    expect(page.locator("main")).to_have_attribute("data-state", "cancelled", timeout=240_000)
    with console_stack.api() as api:
        assert api.get(f"/v1/jobs/{job_id}").json()["state"] == "cancelled"
    page.get_by_role("link", name="All jobs").click()
    row = page.locator("#jobs-list tr", has_text=job_id)
    expect(row).to_contain_text("cancelled")
    shot(page, shots, "jobs")
    page.close()


def steps_shown(locator: Any) -> int:
    """The timesteps the job page shows ("1,230 / 50,000 timesteps")."""
    text = locator.inner_text().strip()
    return int(text.split("/")[0].replace(",", "").strip() or 0)


def test_a_read_key_sees_every_view_and_no_action(console_stack: ConsoleStack, chromium: Any) -> None:
    with console_stack.api() as api:
        job = api.post("/v1/jobs", json={"spec": {"env": {"n_arms": 1}}, "budget": {"timesteps": 50_000}}).json()
    page = open_console(chromium, console_stack)
    page.goto(console_stack.console)
    page.get_by_label("API key", exact=True).fill(READ_KEY)
    page.keyboard.press("Enter")
    expect(page.locator("#scope-badge")).to_have_text("read key")
    expect(page.locator("#task-form")).to_be_visible()
    assert page.locator("#training-options").count() == 0
    configure(page)
    page.evaluate("location.hash = '#/jobs'")
    wait_view(page, "#jobs-list[aria-busy=false]")
    assert page.locator("#new-job").count() == 0
    expect(page.locator("#jobs-list")).to_contain_text(job["id"])
    page.evaluate(f"location.hash = '#/jobs/{job['id'].replace(':', '%3A')}'")
    wait_view(page, "#job-progress")
    assert page.get_by_role("button", name="Cancel job").count() == 0
    page.evaluate("location.hash = '#/policies/policy%3Aur5x4'")
    wait_view(page, "#policy-metrics")
    expect(page.get_by_role("button", name="Download artifact (SB3 zip)")).to_be_visible()
    page.close()
    with console_stack.api() as api:
        assert api.delete(f"/v1/jobs/{job['id']}").status_code == 200


def test_the_policy_view_plays_its_episode_and_offers_both_downloads(
    console_stack: ConsoleStack, chromium: Any, shots: Path
) -> None:
    with console_stack.api(READ_KEY) as api:
        policy = api.get("/v1/policies/policy:ur5x4").json()
        episode = api.get("/v1/policies/policy:ur5x4/episode")
        onnx = api.get("/v1/policies/policy:ur5x4/onnx")
    assert policy["episode_available"] and policy["onnx_available"], policy
    assert episode.status_code == 200 and onnx.status_code == 200
    page = open_console(chromium, console_stack, READ_KEY)
    with page.expect_response(lambda r: r.url.endswith("/v1/policies/policy%3Aur5x4/episode")) as fetched:
        page.goto(f"{console_stack.console}#/policies/policy%3Aur5x4")
    wait_view(page, "#policy-metrics")
    # The page shows the verified bytes the API serves, which the store addressed by their sha256.
    served = fetched.value
    assert served.ok and served.headers["x-content-sha256"] == episode.headers["X-Content-SHA256"]
    assert served.headers["content-length"] == str(len(episode.content))
    assert hashlib.sha256(episode.content).hexdigest() == episode.headers["X-Content-SHA256"]
    gif = page.locator("#policy-episode img")
    expect(gif).to_be_visible()
    expect(gif).to_have_attribute("alt", re.compile("rendered evaluation episode"))
    page.wait_for_function("document.querySelector('#policy-episode img').naturalWidth > 0")
    size = gif.evaluate("(img) => [img.naturalWidth, img.naturalHeight]")
    assert tuple(size) == Image.open(io.BytesIO(episode.content)).size
    assert_every_control_labelled(page)
    # Both downloads are buttons the keyboard reaches and presses.
    downloads = page.locator("#policy-downloads button")
    expect(downloads).to_have_text(["Download artifact (SB3 zip)", "Download ONNX actor"])
    for button, digest in ((downloads.nth(0), policy["sha256"]), (downloads.nth(1), onnx.headers["X-Content-SHA256"])):
        button.focus()
        with page.expect_download() as download:
            page.keyboard.press("Enter")
        assert sha256_of(Path(download.value.path())) == digest
    assert download.value.suggested_filename == "policy_ur5x4.onnx"
    expect(page.locator("#policy-downloads")).to_contain_text("saved.")
    shot(page, shots, "policy")
    page.close()


def current_view(page: Page) -> list[str]:
    """The navigation links marked as the current page."""
    return page.locator("nav a[aria-current=page]").all_inner_texts()


def test_the_policies_list_opens_each_policy_and_the_navigation_marks_where_the_user_is(
    console_stack: ConsoleStack, chromium: Any, shots: Path
) -> None:
    with console_stack.api(READ_KEY) as api:
        stored = api.get("/v1/nodes", params={"label": "Policy", "limit": 100}).json()["items"]
    assert {"policy:ur5x4", "policy:ur5x4_contested"} <= {p["id"] for p in stored}
    page = open_console(chromium, console_stack, READ_KEY)
    page.goto(f"{console_stack.console}#/policies")
    wait_view(page, "#policies-list")
    assert current_view(page) == ["Policies"]
    listing = page.locator("#policies-list tbody tr")
    expect(listing).to_have_count(len(stored))

    def row(policy_id: str) -> Any:
        return listing.filter(has=page.get_by_text(policy_id, exact=True))

    for policy in stored:
        expect(row(policy["id"])).to_contain_text(f"{round(100 * policy['properties']['success_rate'])} %")
    shot(page, shots, "policies")
    name = next(p["properties"]["name"] for p in stored if p["id"] == "policy:ur5x4")
    row("policy:ur5x4").get_by_role("link", name=name, exact=True).click()
    wait_view(page, "#policy-metrics")
    expect(page).to_have_url(re.compile(r"#/policies/policy%3Aur5x4$"))
    assert current_view(page) == ["Policies"]  # a policy's page belongs to the policies
    for hash_, ready, nav in (
        ("#/jobs", "#jobs-list[aria-busy=false]", "Jobs"),
        ("#/graph/resource%3Aur5", "#graph-canvas[data-render-ms]", "Graph"),
        ("#/task", "#task-form", "Task"),
    ):
        page.evaluate(f"location.hash = '{hash_}'")
        wait_view(page, ready)
        assert current_view(page) == [nav], hash_
    page.close()


def test_a_1000_node_neighbourhood_is_drawn_without_freezing_the_page(
    console_stack: ConsoleStack, chromium: Any, shots: Path
) -> None:
    """Last in this module: the hub it ingests stays in the graph the other tests share."""
    hub, n = "resource:console_hub_1000", 1000
    with console_stack.api() as api:
        assert api.post("/v1/ingest", json=browser.hub_batch(hub, n)).status_code == 200
    result = browser.neighbourhood_render(chromium, console_stack.console, hub, key=READ_KEY, limit=n)
    assert result["nodes_drawn"] == n + 1, result
    # No main-thread task while it draws (and for a moment after) is long enough to leave
    # input unanswered: the longest, as the browser's long-task observer reports it.
    assert result["longest_task_ms"] <= browser.NO_FREEZE_MS, result
    # And it answers the keyboard afterwards: expanding a part from the table selects it.
    page = open_console(chromium, console_stack, READ_KEY)
    page.goto(f"{console_stack.console}#/graph/{hub.replace(':', '%3A')}?limit={n}")
    expect(page.locator("#graph-canvas")).to_have_attribute("data-nodes", str(n + 1), timeout=120_000)
    expect(page.locator("#graph-status")).to_contain_text(f"{n} neighbour(s) of {hub}")
    shot(page, shots, "graph-1000", full_page=False)  # the drawing, not the 200-row table under it
    row = page.locator("section[aria-label=Neighbours] tr", has_text="part 0007")
    row.get_by_role("button", name="Expand").focus()
    page.keyboard.press("Enter")
    expect(page.locator("#graph-status")).to_contain_text(f"1 neighbour(s) of {hub}:part_0007, 0 new")
    expect(page.locator("aside.selected")).to_contain_text(f"{hub}:part_0007")
    assert page.locator("#graph-canvas").get_attribute("data-nodes") == str(n + 1)
    page.close()
