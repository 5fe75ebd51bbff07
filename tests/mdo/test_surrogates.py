"""Gaussian RBF response surfaces (001 §II.D eq. 2): the fit interpolates its samples, the width comes
from leave-one-out, and held-out normalized mean-square errors meet 001's 1e-2 on an analytic function
and on hypersonic_xv aerodynamics sampled over 001's five geometry inputs."""

import pickle

import casadi as ca
import numpy as np
import pytest

from reentry.errors import InputError
from reentry.mdo.surrogates import ResponseSurface, fit_surface, latin_hypercube, mach_basis, nmse
from reentry.mdo.xv_aero import (
    XV_ALPHA_ELEVON_DEG,
    XV_INPUTS,
    XV_MACH,
    XV_OUTPUTS,
    XVAeroModel,
    XVMesh,
    fit_xv_model,
    xv_forces,
    xv_reference_altitude,
)


def analytic(p):
    return 1.0 + p[:, 0] + 0.5 * p[:, 1] ** 2 + 0.3 * np.sin(2.0 * p[:, 2]) + p[:, 3] * p[:, 4]


def test_gaussian_surface_of_an_analytic_function_held_out_nmse():
    lo, hi = np.zeros(5), np.ones(5)
    s = latin_hypercube(30, lo, hi, seed=1)
    rs = fit_surface(s, analytic(s), lo, hi)
    test = np.random.default_rng(2).uniform(lo, hi, (200, 5))
    assert nmse(rs(test), analytic(test)) < 1e-2
    # an interpolant: through its samples (to 1e-3 at least: the fit refuses systems worse conditioned
    # than 1/RCOND, so the solve's residual is far smaller); eq. 2's widths are the box over epsilon
    np.testing.assert_allclose(rs(s), analytic(s), rtol=0, atol=1e-3)
    np.testing.assert_allclose(rs(s), analytic(s), rtol=0, atol=1e-6)
    np.testing.assert_allclose(rs.widths, (hi - lo) / rs.epsilon)
    # leave-one-out picked the best of the list: a fixed narrow Gaussian does worse on held-out points
    narrow = fit_surface(s, analytic(s), lo, hi, epsilons=(8.0,))
    assert nmse(narrow(test), analytic(test)) > nmse(rs(test), analytic(test))


def _rounding(rs):
    """The rounding of eq. 2's sum: its terms are w_i φ_i with φ ≤ 1, and the weights of an
    interpolating Gaussian fit are large and of both signs (Σ|w| ~ 3-4e4 for the surfaces below), so two
    summation orders (numpy's SIMD widths differ between machines, CasADi's is its own) agree to a few ε
    Σ|w|, not to ε of the value (measured: 1.4-4.5e-12 apart on an AVX-512 machine)."""
    return 8.0 * np.finfo(float).eps * float(np.abs(rs.weights).sum())


def _gaussian_sum(rs, p):
    """Eq. 2 written out from the surface's fields, one centre at a time."""
    beta = rs.widths
    return rs.offset + sum(
        w * np.exp(-np.sum((p - s) ** 2 / beta**2, axis=-1))
        for w, s in zip(rs.weights, rs.samples, strict=True)
    )


@pytest.mark.parametrize("offset", [True, False])
def test_surface_is_eq2_with_its_own_weights(offset):
    lo, hi = np.array([0.0, -1.0, 10.0]), np.array([1.0, 2.0, 40.0])
    s = latin_hypercube(20, lo, hi, seed=5)
    y = np.cos(s[:, 0] * 2.0) + s[:, 1] ** 2 + 0.05 * s[:, 2]
    rs = fit_surface(s, y, lo, hi, ("a", "b", "c"), offset=offset)
    assert (rs.offset != 0.0) == offset
    # the weights solve K w = y − f₀ (an interpolant through every sample)
    np.testing.assert_allclose(rs(s), y, rtol=0, atol=1e-8 * np.ptp(y))
    test = np.random.default_rng(6).uniform(lo, hi, (50, 3))
    np.testing.assert_allclose(rs(test), _gaussian_sum(rs, test), rtol=0, atol=_rounding(rs))
    # evaluate on separate inputs: the same numbers as the call, broadcast over array shapes
    np.testing.assert_array_equal(rs.evaluate(tuple(test.T)), rs(test))
    grid = rs.evaluate((test[:5, 0][:, None], test[:4, 1][None, :], 25.0))
    assert grid.shape == (5, 4)
    assert grid[2, 3] == pytest.approx(float(rs([test[2, 0], test[3, 1], 25.0])), abs=_rounding(rs))
    assert np.ndim(rs(test[0])) == 0


def test_surface_evaluates_on_casadi_symbols():
    lo, hi = np.zeros(5), np.ones(5)
    s = latin_hypercube(25, lo, hi, seed=1)
    rs = fit_surface(s, analytic(s), lo, hi)
    for sym in (ca.SX, ca.MX):
        p = [sym.sym(f"p{j}") for j in range(5)]
        f = ca.Function("f", [ca.vertcat(*p)], [rs.evaluate(p, xp=ca)])
        test = np.random.default_rng(3).uniform(lo, hi, (40, 5))
        got = np.array([float(f(row)) for row in test])
        np.testing.assert_allclose(got, rs(test), rtol=0, atol=_rounding(rs))
        # and a derivative an NLP would take: CasADi's gradient against a central difference
        g = ca.Function("g", [ca.vertcat(*p)], [ca.gradient(rs.evaluate(p, xp=ca), ca.vertcat(*p))])
        h = 1e-4 * np.eye(5)
        fd = np.array([(rs(test[0] + h[j]) - rs(test[0] - h[j])) / 2e-4 for j in range(5)])
        np.testing.assert_allclose(np.array(g(test[0])).ravel(), fd, rtol=1e-5, atol=1e-6)
    # mixed numbers and symbols
    x = ca.SX.sym("x")
    one = ca.Function("one", [x], [rs.evaluate([0.2, x, 0.4, 0.5, 0.6], xp=ca)])
    assert float(one(0.3)) == pytest.approx(float(rs([0.2, 0.3, 0.4, 0.5, 0.6])), abs=_rounding(rs))


def test_surface_pickles_and_round_trips_a_dict():
    lo, hi = np.zeros(5), np.ones(5)
    s = latin_hypercube(15, lo, hi, seed=2)
    rs = fit_surface(s, analytic(s), lo, hi, anisotropic=False)
    test = np.random.default_rng(9).uniform(lo, hi, (10, 5))
    for back in (pickle.loads(pickle.dumps(rs)), ResponseSurface.from_dict(rs.to_dict())):
        np.testing.assert_array_equal(back(test), rs(test))
        assert back.names == rs.names
    with pytest.raises(InputError):
        ResponseSurface.from_dict({"names": ["a"]})
    with pytest.raises(InputError):
        rs.evaluate([0.1, 0.2])
    with pytest.raises(InputError):
        rs(np.zeros((3, 4)))


def test_surface_inputs_refused():
    with pytest.raises(InputError):
        fit_surface(np.zeros((5, 2)), np.zeros(4), [0, 0], [1, 1])
    with pytest.raises(InputError):
        fit_surface(np.zeros((5, 2)), np.zeros(5), [0, 1], [1, 1])
    with pytest.raises(InputError):
        nmse([1.0, 2.0], [3.0, 3.0])


# a box inside hypersonic_xv's bounds around 001 Table 3 (w_f, h_f, θ_f, c_w, Λ), l_f = 10 m
XV_LO = np.array([1.4, 0.30, 2.0, 2.4, 45.0])
XV_HI = np.array([2.2, 0.48, 5.0, 3.4, 60.0])
MESH = {"panel_size_m": 0.2, "wing_resolution": 8}


@pytest.mark.slow
def test_xv_aerodynamic_surfaces_held_out_nmse():
    """20 Latin-hypercube vehicles fit, 6 random ones held out, at Mach 3 and 6, α = 8°, δ_e = 0: L/q
    and M/q held-out NMSE under 001's 1e-2. D/q is held to 5e-2 only: on this mesh its spread over the
    box (std 0.04 m² on 1.6 m²) is not far above the mesh's own noise (the 0.2 m and 0.1 m meshes of one
    vehicle differ by 0.01 m², unevenly across vehicles), which no interpolant removes."""
    assert len(XV_INPUTS) == 5
    train = latin_hypercube(20, XV_LO, XV_HI, seed=3)
    test = np.random.default_rng(4).uniform(XV_LO, XV_HI, (6, 5))
    points = ((8.0, 0.0),)
    f_train = xv_forces(train, [3.0, 6.0], points, MESH)
    f_test = xv_forces(test, [3.0, 6.0], points, MESH)
    err = {}
    for key in ("L/q", "D/q", "M/q"):
        for i in range(2):
            rs = fit_surface(train, f_train[key][:, i, 0], XV_LO, XV_HI, XV_INPUTS)
            err[key, i] = nmse(rs(test), f_test[key][:, i, 0])
    assert max(err["L/q", 0], err["L/q", 1], err["M/q", 0], err["M/q", 1]) < 1e-2, err
    assert max(err["D/q", 0], err["D/q", 1]) < 5e-2, err
    # the outputs are forces over q (C · S_ref): positive lift, drag, at α = 8°
    assert np.all(f_train["L/q"] > 0.0) and np.all(f_train["D/q"] > 0.0)


# ----------------------------------------------------------------------------- the quadratic XV model

BOX_LO = np.array([1.35, 0.26, 2.5, 2.1, 45.0])
BOX_HI = np.array([2.10, 0.46, 5.0, 3.2, 62.0])


def _closed_form(p, mach, alpha, elevon):
    """(L/q, D/q, M/q) of a made-up vehicle exactly of the model's form: quadratic in α, linear in δ_e
    (lift, moment), even quadratic in δ_e (drag), coefficients smooth in the geometry and in Mach."""
    w, h, th, c, lam = (np.asarray(v) for v in p)
    m = np.asarray(mach)
    slope = 2.0 / np.sqrt(1.0 + (m - 1.0) ** 2)
    lift = 0.05 * w * th + c * (1.0 + 0.1 * w) * slope * alpha + 3.0 * h * alpha**2 + 0.4 * c * elevon
    drag = 0.05 + 0.02 * w + 0.1 * h * th + 0.1 * h * alpha + c * alpha**2 + 0.5 * c * elevon**2
    drag = drag * (1.0 + 0.5 * np.exp(-((m - 1.1) ** 2) / 4.0))
    moment = -0.1 * c * lam / 60.0 - 0.3 * c * slope * alpha + 0.2 * alpha**2 - 0.8 * c * c * elevon
    return lift, drag, moment


def _synthetic_forces(samples):
    out = {k: np.empty((samples.shape[0], len(XV_MACH), 4)) for k in XV_OUTPUTS}
    for k, m in enumerate(XV_MACH):
        for j, (a, d) in enumerate(XV_ALPHA_ELEVON_DEG):
            values = _closed_form(samples.T, m, np.radians(a), np.radians(d))
            for key, v in zip(XV_OUTPUTS, values, strict=True):
                out[key][:, k, j] = v
    return out


@pytest.fixture(scope="module")
def synthetic_model():
    """The model's 96 surfaces fitted with one shape parameter each (``anisotropic=False``, passed
    through ``fit_options``): these tests check the model's form (α, δ_e and Mach structure, scaling,
    CasADi, saving), not the per-input widths, whose Nelder–Mead search is tested above on the analytic
    function. The closed-form vehicle is recovered as well without them (worst held-out NMSE 2.87e-3
    against 2.86e-3 with them), at 0.6 instead of 9.8 CPU-s."""
    train = latin_hypercube(25, BOX_LO, BOX_HI, seed=3)
    return fit_xv_model(train, _synthetic_forces(train), BOX_LO, BOX_HI, anisotropic=False), train


def _xv_basis(mach, xp=np):
    """The cardinal functions over 001 Table 2's Mach numbers."""
    return mach_basis(mach, XV_MACH, xp)


def test_mach_basis_is_a_cubic_spline_of_cardinal_functions():
    grid = np.array(XV_MACH)
    b = np.array(_xv_basis(grid))
    np.testing.assert_allclose(b, np.eye(len(XV_MACH)), atol=1e-12)  # B_k(M_j) = δ_kj
    m = np.linspace(0.0, 7.0, 141)
    b = np.array(_xv_basis(m))
    np.testing.assert_allclose(b.sum(axis=0), 1.0, atol=1e-12)  # constants reproduced
    cubic = 0.3 - grid + 0.2 * grid**2 - 0.05 * grid**3  # not-a-knot: cubics reproduced
    inside = (m >= 0.3) & (m <= 6.0)
    mi = m[inside]
    np.testing.assert_allclose(cubic @ b[:, inside], 0.3 - mi + 0.2 * mi**2 - 0.05 * mi**3, atol=1e-10)
    below, above = m < 0.3, m > 6.0  # held at the ends
    np.testing.assert_allclose(b[:, below], np.eye(8)[:, [0]] * np.ones((1, below.sum())), atol=1e-12)
    np.testing.assert_allclose(b[:, above], np.eye(8)[:, [7]] * np.ones((1, above.sum())), atol=1e-12)
    x = ca.SX.sym("m")
    f = ca.Function("b", [x], [ca.vertcat(*_xv_basis(x, xp=ca))])
    for mm in (0.1, 0.3, 0.8, 1.1, 2.0, 4.5, 6.0, 6.5):
        np.testing.assert_allclose(np.array(f(mm)).ravel(), np.array(_xv_basis(mm)), atol=1e-12)


def test_xv_model_recovers_a_closed_form_vehicle(synthetic_model):
    model, train = synthetic_model
    rng = np.random.default_rng(8)
    p = rng.uniform(BOX_LO, BOX_HI, (60, 5))
    geometry = dict(zip(XV_INPUTS, p.T, strict=True))
    alpha = np.radians(rng.uniform(-2.0, 10.0, 60))
    elevon = np.radians(rng.uniform(-10.0, 10.0, 60))
    for mach in (np.full(60, 4.0), np.full(60, 0.7), rng.uniform(0.3, 6.0, 60)):
        got = model.forces(geometry, mach, alpha, elevon)
        want = _closed_form(p.T, mach, alpha, elevon)
        for key, g, w in zip(XV_OUTPUTS, got, want, strict=True):
            assert nmse(g, w) < 1e-2, (key, nmse(g, w))
    # through its samples at the sampled points: α, δ_e of Table 2 at a grid Mach number
    g = dict(zip(XV_INPUTS, train.T, strict=True))
    lift, _, moment = model.forces(g, 5.0, np.radians(8.0), 0.0)
    want = _closed_form(train.T, 5.0, np.radians(8.0), 0.0)
    np.testing.assert_allclose(lift, want[0], atol=1e-7)
    np.testing.assert_allclose(moment, want[2], atol=1e-7)
    _, drag, _ = model.forces(g, 0.9, 0.0, np.radians(-8.0))
    np.testing.assert_allclose(drag, _closed_form(train.T, 0.9, 0.0, np.radians(-8.0))[1], atol=1e-7)
    # and drag is even in δ_e (001: quadratic; one deflected point)
    _, d_up, _ = model.forces(g, 3.0, 0.05, np.radians(-5.0))
    _, d_down, _ = model.forces(g, 3.0, 0.05, np.radians(5.0))
    np.testing.assert_allclose(d_up, d_down, rtol=1e-12)


def test_xv_model_scales_and_evaluates_on_casadi_symbols(synthetic_model, tmp_path):
    model, _ = synthetic_model
    g10 = dict(zip(XV_INPUTS, [1.6, 0.33, 3.2, 2.6, 52.0], strict=True))
    g20 = {k: 2.0 * v if k.endswith("_m") else v for k, v in g10.items()} | {"fuselage_length_m": 20.0}
    f10, f20 = model.forces(g10, 2.3, 0.07, -0.03), model.forces(g20, 2.3, 0.07, -0.03)
    np.testing.assert_allclose(f20, [4.0 * f10[0], 4.0 * f10[1], 8.0 * f10[2]], rtol=1e-12)
    assert model.bounds(20.0)["fuselage_width_m"] == pytest.approx((2.7, 4.2))
    assert model.bounds()["ramp_angle_deg"] == pytest.approx((2.5, 5.0))
    # every argument a CasADi symbol, against numpy
    syms = {k: ca.SX.sym(k) for k in (*XV_INPUTS, "fuselage_length_m")}
    m, a, d = ca.SX.sym("m"), ca.SX.sym("a"), ca.SX.sym("d")
    out = ca.vertcat(*model.forces(syms, m, a, d, xp=ca))
    f = ca.Function("f", [ca.vertcat(*syms.values()), m, a, d], [out])
    f_coef, f_forces = model.casadi_functions()
    rng = np.random.default_rng(5)
    for _ in range(10):
        x = rng.uniform(BOX_LO, BOX_HI)
        lf = rng.uniform(8.0, 14.0)
        g = dict(zip(XV_INPUTS, x, strict=True)) | {"fuselage_length_m": lf}
        cond = (rng.uniform(0.2, 6.5), rng.uniform(-0.05, 0.2), rng.uniform(-0.2, 0.2))
        want = np.array(model.forces(g, *cond))
        np.testing.assert_allclose(np.array(f([*g.values()], *cond)).ravel(), want, rtol=1e-11, atol=1e-12)
        np.testing.assert_allclose(
            np.array(f_forces(f_coef([*g.values()]), *cond)).ravel(), want, rtol=1e-11, atol=1e-12
        )
    # saved and loaded: the same numbers
    path = tmp_path / "xv.json"
    model.save(path)
    back = XVAeroModel.load(path)
    assert back.mach == model.mach and back.notes == model.notes
    np.testing.assert_array_equal(back.forces(g10, 2.3, 0.07, -0.03), f10)
    path.write_text('{"format": "something else"}')
    with pytest.raises(InputError):
        XVAeroModel.load(path)
    with pytest.raises(InputError):
        model.forces({"fuselage_width_m": 1.5}, 3.0, 0.0, 0.0)


# ----------------------------------------------------------------------------- the XV analysis


def test_fixed_around_count_keeps_the_fuselage_layout():
    """XVMesh's per-vehicle panel size keeps the hull's panels the same across a width at which a fixed
    panel size changes the around-section count (w_f 1.70 -> 1.72 m at 0.2 m panels)."""
    from reentry.geometry.families.blended import blended_mesh
    from reentry.geometry.families.hypersonic_xv import HypersonicXVParameters, _fuselage

    def hull_panels(width, layout):
        params = dict(zip(XV_INPUTS, [width, 0.36, 3.5, 2.6, 53.0], strict=True)) | {
            "fuselage_length_m": 10.0
        }
        ps = layout.parameters(params)["panel_size_m"] if layout else 0.2
        hull, _ = blended_mesh(_fuselage(HypersonicXVParameters(**params)), ps)
        return hull.n_panels, ps

    (a, _), (b, _) = hull_panels(1.70, None), hull_panels(1.72, None)
    assert a != b  # the step the fixed count removes
    layout = XVMesh(28)
    counts = {w: hull_panels(w, layout) for w in (1.40, 1.70, 1.72, 2.05)}
    # along the body the count follows the panel size; around it is 28 for every width
    for n, ps in counts.values():
        n_x = int(np.ceil(10.0 / ps))
        assert n == 28 * n_x + 28 * 3  # sections × stations + the base cap's three rings
    with pytest.raises(InputError):
        XVMesh(18)


def test_the_panel_method_airframe_is_the_same_for_every_vehicle():
    """XV_SUBSONIC_MESH's airframe (XVMesh.airframe_panels): at opposite corners of the sampled box the
    same trailing edges (on 16 panels around, the base's lower corner edge of the thinnest, widest
    fuselage turned "spanwise" and shed a base wake: M/q at α = 8° jumped by 0.8 m³), the elevon
    deflected on the same wing panels, and L/q, M/q at Mach 0.3, α = 8° smooth in c_w where the family's
    mesh on a fixed station count wobbled (second differences 50 % and 54 % of the first over these
    steps; here 3 % and 8 %)."""
    from reentry.aero.wake import trailing_edges
    from reentry.geometry.components import flip_slivers, symmetrized
    from reentry.mdo.xv_aero import XV_SLIVER_AREA, XV_SUBSONIC_MESH, _xv_airframe, xv_aero_models

    options = xv_aero_models()[2].potential

    def airframe(row, elevon=0.0):
        params = dict(zip(XV_INPUTS, row, strict=True)) | {"fuselage_length_m": 10.0, "elevon_deg": elevon}
        mesh = flip_slivers(
            _xv_airframe(params | XV_SUBSONIC_MESH.parameters(params), XV_SUBSONIC_MESH), 1e-3
        )
        return symmetrized(mesh) or mesh

    thin_wide, thick_narrow = airframe([2.10, 0.26, 5.0, 3.2, 62.0]), airframe([1.35, 0.46, 2.5, 2.1, 45.0])
    counts = [trailing_edges(m, options).count for m in (thin_wide, thick_narrow)]
    assert counts[0] == counts[1], counts
    deflected = airframe([2.10, 0.26, 5.0, 3.2, 62.0], -8.0)
    assert (deflected.tags == "wing_right").sum() == (thin_wide.tags == "wing_right").sum()
    assert XV_SLIVER_AREA == 1e-3
    rows = [[1.725, 0.36, 3.75, c, 53.5] for c in (2.3933, 2.4667, 2.54)]
    f = xv_forces(rows, [0.3], ((8.0, 0.0),))
    for key in ("L/q", "M/q"):
        y = f[key][:, 0, 0]
        assert abs(y[2] - 2.0 * y[1] + y[0]) < 0.15 * abs(y[2] - y[0]), (key, y)


def test_xv_forces_on_a_coarse_mesh_every_regime():
    """One vehicle at 001's subsonic (panel method), transonic (blend) and a supersonic Mach number."""
    row = [1.7, 0.36, 3.5, 2.6, 53.0]
    coarse = XVMesh(16, 4)
    alphas = ((0.0, 0.0), (4.0, 0.0), (8.0, 0.0))
    f = xv_forces([row], [0.3, 1.1, 3.0], alphas, mesh=coarse)  # the panel method on XV_SUBSONIC_MESH
    lift, drag = f["L/q"][0], f["D/q"][0]
    assert lift.shape == (3, 3)
    assert np.all((lift[:, 2] > 1.0) & (lift[:, 2] < 10.0)), lift  # C_L at 8°: 0.2–2 on the ~4.6 m² wing
    assert np.all(np.diff(lift, axis=1) > 0.0)  # lift grows with α at every Mach
    assert np.all(drag > 0.0) and np.all(drag[:, 2] > drag[:, 0])
    assert drag[1, 0] > max(drag[0, 0], drag[2, 0])  # the transonic drag rise
    # the elevon (supersonic): trailing edge up (δ_e = −8°) gives less lift and a nose-up moment
    f = xv_forces([row], [3.0], XV_ALPHA_ELEVON_DEG, mesh=coarse)
    assert f["L/q"][0, 0, 3] < f["L/q"][0, 0, 0] and f["M/q"][0, 0, 3] > f["M/q"][0, 0, 0]
    assert f["D/q"][0, 0, 3] > f["D/q"][0, 0, 0]
    # D/q at α = 0 is the inviscid drag plus the turbulent flat-plate build-up C_f FF S_wet, Re on the
    # vehicle length at the 50 kPa altitude (Raymer eqs. 12.27, 12.31)
    from reentry.aero.lowspeed import body_form_factor, fineness_ratio, turbulent_skin_friction
    from reentry.atmosphere.us76 import US76_ATMOSPHERE
    from reentry.geometry import vehicle_mesh

    inviscid = xv_forces([row], [3.0], ((0.0, 0.0),), mesh=coarse, dynamic_pressure=None)["D/q"][0, 0, 0]
    params = dict(zip(XV_INPUTS, row, strict=True)) | {"fuselage_length_m": 10.0}
    m = vehicle_mesh("hypersonic_xv", params | coarse.parameters(params))
    wet = float(m.areas[~np.isin(m.tags, ["base", "engine_exit"])].sum())
    h = xv_reference_altitude([3.0])
    air = US76_ATMOSPHERE(h)
    re = air.density * 3.0 * air.speed_of_sound * m.length / air.viscosity
    build_up = turbulent_skin_friction(re, 3.0)[0] * body_form_factor(max(fineness_ratio(m), 3.0)) * wet
    assert f["D/q"][0, 0, 0] - inviscid == pytest.approx(build_up, rel=1e-9)
    assert 0.7 * air.pressure[0] * 9.0 == pytest.approx(50e3, rel=1e-6)
    assert xv_reference_altitude([0.3])[0] == 0.0  # 50 kPa is below sea level at Mach 0.3
