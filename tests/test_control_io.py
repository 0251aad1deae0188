"""gcp.json / lines.json / gps.json: the documented schemas, read back, and bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gltex.errors import InputError
from gltex.io.control import (ControlLine, ControlPoint, GpsPriors, read_gcps, read_gps,
                              read_lines, write_gcps, write_gps, write_lines)

GCP_DOC = {"points": [
    {"id": "GCP01", "name": "corner", "xyz": [651003.5, 6861032.25, 40.0], "sigma": 0.02,
     "observations": [{"image": "a.jpg", "xy": [596.5, 367.0]},
                      {"image": "b.jpg", "xy": [10, 20]}]},
    {"id": "GCP02", "xyz": [1, 2, 3], "sigma": 1, "observations": []}]}
LINES_DOC = {"lines": [
    {"id": "L01", "endpoints": [[0, 0, 40], [0, 0, 50]], "sigma_px": 0.5,
     "observations": [{"image": "a.jpg", "points": [[1, 2], [3, 4], [5, 6]]}]},
    {"id": "L02", "endpoints": [[0, 0, 0], [1, 0, 0]], "observations": []}]}
GPS_DOC = {"sigma": [3, 3, 5], "positions": {"a.jpg": [1.5, 2, 3], "b.jpg": [4, 5, 6]}}


def put(tmp_path, name, doc):
    p = tmp_path / name
    p.write_text(json.dumps(doc) if not isinstance(doc, str) else doc)
    return p


def test_documented_schemas_read_as_written(tmp_path):
    gcps = read_gcps(put(tmp_path, "gcp.json", GCP_DOC))
    assert [g.id for g in gcps] == ["GCP01", "GCP02"]
    np.testing.assert_array_equal(gcps[0].xyz, [651003.5, 6861032.25, 40.0])
    assert gcps[0].sigma == 0.02 and gcps[0].extra == {"name": "corner"}
    assert [n for n, _ in gcps[0].observations] == ["a.jpg", "b.jpg"]
    np.testing.assert_array_equal(gcps[0].observations[0][1], [596.5, 367.0])

    lines = read_lines(put(tmp_path, "lines.json", LINES_DOC))
    assert lines[0].sigma_px == 0.5 and lines[1].sigma_px is None
    np.testing.assert_array_equal(lines[0].endpoints, [[0, 0, 40], [0, 0, 50]])
    assert lines[0].observations[0][1].shape == (3, 2)

    gps = read_gps(put(tmp_path, "gps.json", GPS_DOC))
    np.testing.assert_array_equal(gps.sigma, [3, 3, 5])
    np.testing.assert_array_equal(gps.positions["a.jpg"], [1.5, 2, 3])


def test_writers_produce_the_documented_json(tmp_path):
    g = [ControlPoint("P1", np.array([1.0, 2, 3]), 0.05, [("a.jpg", np.array([4.0, 5]))])]
    ln = [ControlLine("L1", np.array([[0.0, 0, 0], [0, 0, 1]]), None,
                      [("a.jpg", np.array([[1.0, 2], [3, 4]]))])]
    gp = GpsPriors(np.array([1.0, 1, 2]), {"a.jpg": np.array([7.0, 8, 9])})
    assert json.loads(write_gcps(tmp_path / "g.json", g).read_text()) == {"points": [
        {"id": "P1", "xyz": [1, 2, 3], "sigma": 0.05,
         "observations": [{"image": "a.jpg", "xy": [4, 5]}]}]}
    assert json.loads(write_lines(tmp_path / "l.json", ln).read_text()) == {"lines": [
        {"id": "L1", "endpoints": [[0, 0, 0], [0, 0, 1]],
         "observations": [{"image": "a.jpg", "points": [[1, 2], [3, 4]]}]}]}
    assert json.loads(write_gps(tmp_path / "p.json", gp).read_text()) == {
        "sigma": [1, 1, 2], "positions": {"a.jpg": [7, 8, 9]}}


@pytest.mark.parametrize("reader,doc,message", [
    (read_gcps, "{not json", "not valid JSON"),
    (read_gcps, {"pts": []}, "'points'"),
    (read_gcps, {"points": [{"id": "A", "xyz": [1, 2], "sigma": 1}]}, "expected 3 numbers"),
    (read_gcps, {"points": [{"id": "A", "xyz": [1, 2, float("nan")], "sigma": 1}]},
     "not a finite"),
    (read_gcps, {"points": [{"id": "A", "xyz": [1, 2, 3], "sigma": -1}]}, "positive"),
    (read_gcps, {"points": [{"id": "A", "xyz": [1, 2, 3], "sigma": 1},
                            {"id": "A", "xyz": [1, 2, 3], "sigma": 1}]}, "twice"),
    (read_gcps, {"points": [{"id": "A", "xyz": [1, 2, 3], "sigma": 1,
                             "observations": [{"xy": [1, 2]}]}]}, "'image'"),
    (read_lines, {"lines": [{"id": "L", "endpoints": [[0, 0, 0], [0, 0, 0]]}]}, "coincide"),
    (read_lines, {"lines": [{"id": "L", "endpoints": [[0, 0, 0], [0, 0, 1]],
                             "observations": [{"image": "a", "xy": [[1, 2]]}]}]}, "'points'"),
    (read_gps, {"sigma": [1, 1], "positions": {}}, "sigma"),
    (read_gps, {"sigma": [1, 1, 1], "images": []}, "'positions'"),
])
def test_bad_files_name_the_file_and_the_problem(tmp_path, reader, doc, message):
    p = put(tmp_path, "bad.json", doc)
    with pytest.raises(InputError) as err:
        reader(p)
    assert message in str(err.value) and "bad.json" in str(err.value)


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="not found"):
        read_gps(tmp_path / "gps.json")
