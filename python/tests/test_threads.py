"""Renders from Python threads: separate renderers at once, a shared one in turn, the GIL
released while they run."""

import threading
import time

import numpy as np

import facet


def bunny_scene(bunny, azimuth):
    scene = facet.Scene()
    scene.add(bunny, material="brass")
    scene.frame(azimuth=azimuth)
    return scene


def test_two_threads_two_renderers(bunny):
    azimuths = [0, 40, 80, 120, 160, 200]
    expected = {a: facet.Renderer().render(bunny_scene(bunny, a), 200, 150, mode="phong").color.copy()
                for a in azimuths}
    results, errors = {}, []

    def work(offset):
        try:
            renderer = facet.Renderer(threads=1)
            for k in range(3):
                for a in azimuths[offset::2]:
                    results[(offset, k, a)] = renderer.render(bunny_scene(bunny, a), 200, 150, mode="phong").color
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 3 * len(azimuths)
    for (_, _, a), color in results.items():
        assert np.array_equal(color, expected[a])


def test_one_renderer_shared_by_threads(bunny):
    renderer = facet.Renderer()
    scenes = [bunny_scene(bunny, a) for a in (0, 90)]
    expected = [renderer.render(s, 120, 90).color.copy() for s in scenes]
    out = [[], []]

    def work(i):
        for _ in range(10):
            out[i].append(renderer.render(scenes[i], 120, 90).color)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(2):
        assert len(out[i]) == 10 and all(np.array_equal(c, expected[i]) for c in out[i])


def test_the_gil_is_released_while_rendering(bunny):
    """While one thread renders on one core, the main thread runs Python on the other: its
    clock readings cover each render with no gap near the render's length (a render holding
    the GIL would leave a gap as long as itself in every one). Counted over ten renders, so
    that the machine taking the main thread off its core once in a while does not decide it."""
    scene = bunny_scene(bunny, 30)
    renderer = facet.Renderer(threads=1)
    renderer.render(scene, 1600, 1200, mode="phong", samples=16)  # buffers made once
    spans = []

    def work():
        for _ in range(10):
            start = time.perf_counter()
            renderer.render(scene, 1600, 1200, mode="phong", samples=16)
            spans.append((start, time.perf_counter()))

    readings = []
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        readings.append(time.perf_counter())
    t.join()
    readings = np.array(readings)
    covered = 0
    for start, end in spans:
        assert end - start > 0.01, "a render too short to tell"
        inside = readings[(readings >= start) & (readings <= end)]
        gaps = np.diff(np.concatenate([[start], inside, [end]]))
        covered += gaps.max() < 0.5 * (end - start)
    assert covered >= 8, f"only {covered} of 10 renders ran beside Python"
