"""Tests of the Python module global_conformal (issue 26).

ctest runs them with PYTHONPATH set to the module's build directory,
GCP_DATA_DIR to data/ and, when the examples are built, GCP_GCPARAM to the
gcparam program, whose JSON reports give the C++ API's period matrices.
"""

import json
import os
import subprocess
import threading

import numpy as np
import pytest

import global_conformal as gc

DATA = os.environ.get("GCP_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))


def data(name):
    return os.path.join(DATA, name)


def mesh(name):
    return gc.read_mesh(data(name))


# ------------------------------------------------ the same numbers as the C++ API

@pytest.mark.parametrize("name", ["eight.off", "double-torus.obj", "torus.obj", "chipped-torus.obj"])
def test_period_matrix_is_that_of_gcparam(name, tmp_path):
    gcparam = os.environ.get("GCP_GCPARAM")
    if not gcparam:
        pytest.skip("GCP_GCPARAM is not set (the examples are not built)")
    report_path = tmp_path / "report.json"
    subprocess.run([gcparam, data(name), "--report", str(report_path)], check=True, stdout=subprocess.DEVNULL)
    report = json.loads(report_path.read_text())
    expected = np.array(report["period_matrix"]["re"]) + 1j * np.array(report["period_matrix"]["im"])
    V, F = mesh(name)
    from_arrays = gc.holomorphic_forms(V, F)["period_matrix"]
    from_file = gc.holomorphic_forms(data(name))["period_matrix"]
    assert from_arrays.shape == expected.shape
    assert np.abs(from_arrays - expected).max() <= 1e-12
    assert np.abs(from_file - expected).max() <= 1e-12
    if "tau" in report:
        tau = gc.holomorphic_forms(V, F)["tau"]
        assert abs(tau - complex(report["tau"]["re"], report["tau"]["im"])) <= 1e-12


def test_int32_and_int64_faces_and_both_solvers_agree():
    V, F = mesh("eight.off")
    reference = gc.holomorphic_forms(V, F)["period_matrix"]
    assert np.array_equal(gc.holomorphic_forms(V, F.astype(np.int32))["period_matrix"], reference)
    assert np.array_equal(gc.holomorphic_forms(V, F.astype(np.uint32))["period_matrix"], reference)
    ldlt = gc.holomorphic_forms(V, F, solver="ldlt")["period_matrix"]
    assert np.abs(ldlt - reference).max() <= 1e-10
    if gc.has_cholmod:
        assert np.array_equal(gc.holomorphic_forms(V, F, solver="cholmod")["period_matrix"], reference)


# ------------------------------------------------ what each function returns

def test_topology_of_the_genus_two_mesh():
    V, F = mesh("eight.off")
    t = gc.topology(V, F)
    assert t["genus"] == 2 and t["euler_characteristic"] == -2
    assert t["boundary_loops"] == []
    assert len(t["generators"]) == 4 and t["generator_lengths"].shape == (4,)
    K = t["intersection_form"]
    assert K.shape == (4, 4) and np.array_equal(K, -K.T) and round(abs(np.linalg.det(K))) == 1
    edges = {tuple(sorted(e)) for e in t["edges"].tolist()}
    assert len(edges) == t["number_of_edges"] == len(t["edges"])
    for loop in t["generators"]:  # closed loops along edges of the mesh
        for a, b in zip(loop, np.roll(loop, -1)):
            assert (min(a, b), max(a, b)) in edges
    assert 0 < len(t["cut_edges"]) < t["number_of_edges"]


def test_boundary_loops_of_a_bordered_mesh():
    t = gc.topology(data("chipped-torus.obj"))
    assert t["genus"] == 1 and len(t["boundary_loops"]) == 1
    assert len(t["generators"]) == 2  # 2g + b - 1


def test_forms_and_their_conjugates():
    V, F = mesh("eight.off")
    h = gc.holomorphic_forms(V, F)
    assert (h["genus"], h["period_genus"], h["number_of_forms"], h["bordered"]) == (2, 2, 2, False)
    E = len(h["edges"])
    assert h["harmonic"].shape == (E, 4) and h["conjugate_forms"].shape == (E, 4)
    assert h["holomorphic"].shape == (E, 2) and h["holomorphic"].dtype == np.complex128
    assert np.allclose(h["conjugate_forms"], h["harmonic"] @ h["conjugate"])
    assert h["tau"] is None and h["lattice_minima"].shape == (8,)
    assert h["residuals"]["closedness"] < 1e-12 and h["residuals"]["im_period_min_eigenvalue"] > 0
    assert h["timings"]["total_ms"] > 0
    torus = gc.holomorphic_forms(data("torus.obj"))
    assert torus["tau"] is not None and torus["tau"].imag >= 1


def test_bordered_forms_come_from_the_double_cover():
    h = gc.holomorphic_forms(data("chipped-torus.obj"))
    assert h["bordered"] and h["period_genus"] == 2 and h["number_of_forms"] == 2
    assert np.allclose(h["conjugate_forms"], h["holomorphic"].imag)


def test_conformal_map_of_the_most_uniform_form_and_of_given_coefficients():
    V, F = mesh("eight.off")
    m = gc.conformal_map(V, F)
    assert m["uv"].shape == (len(F), 3, 2) and np.isfinite(m["uv"]).all()
    assert m["coefficients"].shape == (2,)
    assert m["zero_multiplicities"].sum() == 2 * 2 - 2
    first = gc.conformal_map(V, F, coefficients=[1, 0])
    assert np.array_equal(first["coefficients"], [1, 0])
    # The map integrates the form: along an edge inside a face, the UV difference is the form's value.
    h = gc.holomorphic_forms(V, F)
    phi = dict(zip(map(tuple, h["edges"].tolist()), h["holomorphic"][:, 0]))
    a, b = F[0, 0], F[0, 1]
    du = first["uv"][0, 1] - first["uv"][0, 0]
    value = phi[(a, b)] if (a, b) in phi else -phi[(b, a)]
    assert abs(complex(du[0], du[1]) - value) < 1e-12


def test_genus_zero_maps():
    s = gc.map_to_sphere(data("spot.obj"))
    assert np.abs(np.linalg.norm(s["points"], axis=1) - 1).max() < 1e-12
    assert s["distortion"]["flipped_faces"] == 0
    d = gc.map_to_disk(data("face.obj"))
    assert np.linalg.norm(d["uv"], axis=2).max() <= 1 + 1e-12
    assert d["distortion"]["flipped_faces"] == 0


def test_atlas_of_the_double_torus():
    a = gc.conformal_atlas(data("double-torus.obj"))
    assert len(a["charts"]) == 2 and len(a["separators"]) == 1
    for chart in a["charts"]:
        assert abs(chart["covering"] - 1) < 1e-9 and chart["flipped_faces"] == 0
    T = len(a["triangles"])
    assert a["corner_uv"].shape == (T, 3, 2) and a["triangle_charts"].shape == (T,)
    assert set(a["triangle_charts"].tolist()) == {0, 1}
    V, _ = mesh("double-torus.obj")
    assert np.array_equal(a["points"][: a["input_vertices"]], V)
    assert all(len(s["legs"]) == 1 for s in a["separators"])


def test_atlas_with_bent_separators_only():
    a = gc.conformal_atlas(data("double-torus.obj"), separators="bent")
    assert len(a["charts"]) == 2 and len(a["separators"]) == 1
    s = a["separators"][0]
    assert len(s["legs"]) >= 2 and abs(s["legs"].sum() - s["segment"]) <= 1e-12 * abs(s["segment"])
    assert all(chart["flipped_faces"] == 0 for chart in a["charts"])


def test_two_threads_at_once_give_the_results_of_one():
    """The computations release the GIL: two threads run them at once."""
    V, F = mesh("double-torus.obj")
    expected = gc.holomorphic_forms(V, F)["period_matrix"]
    results = [None, None]

    def run(k):
        results[k] = gc.holomorphic_forms(V, F)["period_matrix"]

    threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, expected) for r in results)


# ------------------------------------------------ errors of the library: Error and its code

@pytest.mark.parametrize("name, code", [
    ("fan3.obj", gc.ErrorCode.ERROR_NON_MANIFOLD_EDGE),
    ("hourglass_ico.obj", gc.ErrorCode.ERROR_NON_MANIFOLD_VERTEX),
    ("moebius.obj", gc.ErrorCode.ERROR_NON_ORIENTABLE),
    ("inverted_triangles.obj", gc.ErrorCode.ERROR_INCONSISTENT_ORIENTATION),
    ("degtri_four.off", gc.ErrorCode.ERROR_DEGENERATE_FACE),
    ("teapot.obj", gc.ErrorCode.ERROR_DISCONNECTED),
    ("no_such_file.off", gc.ErrorCode.ERROR_FILE_NOT_FOUND),
    ("SOURCES.md", gc.ErrorCode.ERROR_UNKNOWN_FILE_FORMAT),
])
def test_invalid_files_raise_error_with_their_code(name, code):
    for call in (gc.validate, gc.read_mesh, gc.topology, gc.holomorphic_forms, gc.conformal_map):
        with pytest.raises(gc.Error) as raised:
            call(data(name))
        assert raised.value.code == code and raised.value.code.name == code.name
        assert isinstance(raised.value, RuntimeError) and raised.value.message
        assert raised.value.message in str(raised.value)


def test_repair_makes_a_non_manifold_file_valid():
    V, F = gc.read_mesh(data("fan3.obj"), repair=True)
    gc.validate(V, F)


def square():
    """Two triangles of the unit square, counterclockwise."""
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)
    F = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int64)
    return V, F


@pytest.mark.parametrize("make, code", [
    (lambda V, F: (V, F[:0]), gc.ErrorCode.ERROR_EMPTY_MESH),
    (lambda V, F: (V, np.array([[0, 1, 2], [0, 3, 2]])), gc.ErrorCode.ERROR_INCONSISTENT_ORIENTATION),
    (lambda V, F: (np.vstack([V, [[2, 0, 0]]]), np.array([[0, 1, 4]])), gc.ErrorCode.ERROR_DEGENERATE_FACE),
    (lambda V, F: (V, np.array([[0, 1, 1]])), gc.ErrorCode.ERROR_DEGENERATE_FACE),
    (lambda V, F: (np.vstack([V, V + 5]), np.array([[0, 1, 2], [4, 5, 6]])), gc.ErrorCode.ERROR_DISCONNECTED),
    (lambda V, F: (np.vstack([V, [[0.5, 0.5, 1], [0.5, 0.5, -1]]]), np.array([[0, 2, 1], [0, 1, 4], [0, 5, 1]])),
     gc.ErrorCode.ERROR_NON_MANIFOLD_EDGE),
    (lambda V, F: (V * 1e250, F), gc.ErrorCode.ERROR_COORDINATE_OUT_OF_RANGE),
])
def test_invalid_arrays_raise_error_with_their_code(make, code):
    V, F = make(*square())
    with pytest.raises(gc.Error) as raised:
        gc.validate(V, F)
    assert raised.value.code == code


@pytest.mark.parametrize("call, code", [
    (lambda: gc.holomorphic_forms(data("sphere.obj")), gc.ErrorCode.ERROR_NO_HOLOMORPHIC_FORMS),
    (lambda: gc.map_to_sphere(data("torus.obj")), gc.ErrorCode.ERROR_WRONG_PARAMETER),
    (lambda: gc.map_to_disk(data("spot.obj")), gc.ErrorCode.ERROR_WRONG_PARAMETER),
    (lambda: gc.conformal_atlas(data("chipped-torus.obj")), gc.ErrorCode.ERROR_WRONG_PARAMETER),
    (lambda: gc.conformal_atlas(data("double-torus.obj"), separators="curved"), gc.ErrorCode.ERROR_WRONG_PARAMETER),
    (lambda: gc.conformal_map(data("eight.off"), coefficients=[1, 0, 0]),
     gc.ErrorCode.ERROR_WRONG_NUMBER_OF_COEFFICIENTS),
    (lambda: gc.conformal_map(data("eight.off"), coefficients=[0, 0]), gc.ErrorCode.ERROR_INVALID_COEFFICIENTS),
    (lambda: gc.conformal_map(data("eight.off"), coefficients=[np.nan, 1]), gc.ErrorCode.ERROR_INVALID_COEFFICIENTS),
])
def test_wrong_topology_and_coefficients_raise_error_with_their_code(call, code):
    with pytest.raises(gc.Error) as raised:
        call()
    assert raised.value.code == code


def test_a_wrong_number_of_coefficients_is_said():
    with pytest.raises(gc.Error, match="3 coefficients given, the mesh has 2 basis forms"):
        gc.conformal_map(data("eight.off"), coefficients=[1, 0, 0])


def test_error_codes_are_those_of_the_library():
    assert int(gc.ErrorCode.OK) == 0 and int(gc.ErrorCode.ERROR_NON_MANIFOLD_EDGE) == 6
    assert list(gc.ErrorCode)[-1].name == "ERROR_INVALID_COEFFICIENTS"


# ------------------------------------------------ errors of the arrays: TypeError and ValueError

@pytest.mark.parametrize("make, exception, text", [
    (lambda V, F: (V.astype(np.float32), F), TypeError, "V must have dtype float64"),
    (lambda V, F: (V.tolist(), F), TypeError, "V must be a NumPy array"),
    (lambda V, F: (V, F.astype(np.float64)), TypeError, "F must have an integer dtype"),
    (lambda V, F: (V, F.astype(np.int16)), TypeError, "F must have an integer dtype"),
    (lambda V, F: (V[:, :2].copy(), F), ValueError, r"V must have shape \(rows, 3\), not \(4, 2\)"),
    (lambda V, F: (V, F.ravel()), ValueError, r"F must have shape \(rows, 3\), not \(6,\)"),
    (lambda V, F: (np.asfortranarray(V), F), ValueError, "V must be C-contiguous"),
    (lambda V, F: (V, np.hstack([F, F])[:, ::2]), ValueError, "F must be C-contiguous"),
    (lambda V, F: (V, F + 2), ValueError, r"F\[0, 2\] = 4 is not a row of V, which has 4 rows"),
    (lambda V, F: (V, F - 1), ValueError, r"F\[0, 0\] = -1 is not a row of V"),
    (lambda V, F: (np.where(np.arange(12).reshape(4, 3) == 4, np.nan, V), F), ValueError,
     r"V\[1\] = \(1, nan, 0\) is not finite"),
    (lambda V, F: (np.where(np.arange(12).reshape(4, 3) == 0, np.inf, V), F), ValueError, r"V\[0\] .* is not finite"),
    (lambda V, F: (V, None), TypeError, "F is missing"),
])
def test_bad_arrays_raise_python_errors(make, exception, text):
    V, F = make(*square())
    for call in (gc.validate, gc.topology, gc.holomorphic_forms, gc.conformal_map, gc.map_to_disk):
        with pytest.raises(exception, match=text):
            call(V, F)


def test_bad_arguments_raise_python_errors():
    V, F = square()
    with pytest.raises(ValueError, match="solver must be 'default', 'ldlt' or 'cholmod'"):
        gc.holomorphic_forms(V, F, solver="qr")
    with pytest.raises(TypeError, match="either a file path alone or the arrays"):
        gc.topology(data("eight.off"), F)
    with pytest.raises(ValueError, match="centre must be -1"):
        gc.map_to_disk(V, F, centre=7)
    with pytest.raises(TypeError, match="coefficients must be None or a one-dimensional"):
        gc.conformal_map(data("eight.off"), coefficients=[[1, 0]])


def test_every_function_has_a_docstring():
    for name in ("read_mesh", "validate", "topology", "holomorphic_forms", "conformal_map", "map_to_sphere",
                 "map_to_disk", "conformal_atlas"):
        assert len(getattr(gc, name).__doc__) > 100, name
    assert gc.Error.__doc__ and gc.ErrorCode.__doc__ and gc.__doc__
