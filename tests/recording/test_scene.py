"""Geometry of the top view: bearings, rays, outlines (hand-computed expectations)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.recording.scene import closed_polygon, heading_vector, ray_segments, sensor_bearings


def test_bearings_span_the_front_half_in_equal_steps():
    bearings = np.rad2deg(sensor_bearings(67))
    assert bearings[0] == pytest.approx(-90.0)
    assert bearings[33] == pytest.approx(0.0)
    assert bearings[-1] == pytest.approx(90.0)
    assert np.diff(bearings) == pytest.approx(np.full(66, 180.0 / 66))


def test_a_ray_starts_on_the_rim_and_ends_at_the_hit():
    # Robot at (1, 2) facing +y: the middle ray (bearing 0) points along +y, the first
    # (bearing -90°, to the right) along +x.
    bearings = np.deg2rad([-90.0, 0.0])
    segments = ray_segments(
        np.array([1.0, 2.0, np.pi / 2]), np.array([0.5, 3.0]), bearings, radius=1.0
    )
    assert segments[1, 0] == pytest.approx([1.0, 3.0])
    assert segments[1, 1] == pytest.approx([1.0, 6.0])
    assert segments[0, 0] == pytest.approx([2.0, 2.0])
    assert segments[0, 1] == pytest.approx([2.5, 2.0])


def test_a_ray_that_hits_nothing_is_drawn_at_full_range():
    segments = ray_segments(
        np.zeros(3), np.array([np.inf, 100.0]), np.zeros(2), radius=1.0, max_range=8.0
    )
    lengths = np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1)
    assert lengths == pytest.approx([8.0, 8.0])
    assert segments[0, 1] == pytest.approx([9.0, 0.0])


def test_outlines_are_closed_once():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    strip = closed_polygon(square)
    assert strip.shape == (5, 2)
    assert np.array_equal(strip[0], strip[-1])
    assert closed_polygon(strip).shape == (5, 2)


def test_a_bad_footprint_is_refused_with_its_shape():
    with pytest.raises(ValueError, match=r"\(3,\)"):
        closed_polygon(np.zeros(3))


def test_heading_vector_has_the_radius_length():
    assert heading_vector(np.array([5.0, 5.0, np.pi]), 2.0) == pytest.approx([-2.0, 0.0])


def test_rays_of_several_iterations_at_once_match_one_by_one():
    poses = np.array([[0.0, 0.0, 0.0], [3.0, -1.0, 2.0]])
    distances = np.array([[1.0, np.inf, 2.5], [0.0, 4.0, np.inf]])
    bearings = np.deg2rad([-90.0, 0.0, 90.0])
    both = ray_segments(poses, distances, bearings)
    assert both.shape == (2, 3, 2, 2)
    for i in range(2):
        assert np.allclose(both[i], ray_segments(poses[i], distances[i], bearings))
