"""001 §II.D response surfaces of the hypersonic XV: the Gaussian RBF surfaces (eq. 2) of L/q, D/q and M/q
over the five geometry inputs (w_f, h_f, θ_f, c_w, Λ; l_f = 10 m) at 001 Table 2's eight Mach numbers
(0.3, 0.7, 0.9 panel method; 1.1 the transonic blend; 3–6 tangent cone / Prandtl–Meyer) and its four
(α, δ_e) points, plus Mach 1.5 and 2 (so that the spline over Mach does not bridge 1.1–3), skin friction
included at 50 kPa (sea level below Mach 0.84), from Latin-hypercube and infill vehicles, checked on random
held-out vehicles by the normalized mean-square error (001: < 1e-2 with 15–30 samples). Writes the
fitted :class:`reentry.mdo.surrogates.XVAeroModel` with ``-o PATH`` (the shipped one is
src/reentry/mdo/data/xv_aero_model.json); ``--forces PATH.npz`` keeps the analysis (and the
arrangement) for a refit.

    nice -n 10 .venv/bin/python examples/trajopt/xv_response_surfaces.py --samples 30 --held-out 12 \
        -o src/reentry/mdo/data/xv_aero_model.json --forces /tmp/xv_forces.npz

The 30 training vehicles: 20 of a centred-discrepancy Latin hypercube (seed 3), then two rounds of 5
chosen among 4000 random candidates where the mean power function of all 120 surfaces fitted so far is
largest (``--initial``, ``--batch``, ``--candidates``; :func:`reentry.mdo.surrogates.infill`): 001's
"optimized" arrangement, whose ref. [13] it does not print. The surfaces up to Mach 1.1 take a ridge
chosen by leave-one-out (the panel method's forces scatter between nearby vehicles); those above
interpolate.

Measured (12 held out; inclination mesh 28 fuselage panels around a section, 8 per wing chord; the panel
method on XV_SUBSONIC_MESH's airframe, 24 × 40 hull panels and 6 per chord, the same for every vehicle;
c_w 2.1–2.9 m, see ``LOWER``; 2 shared cores, another run beside it): analysis and infill 244 s for the
84 vehicles' meshes, fit 10 s for the 120 surfaces; xv_screen dropped none of the 1200 training cells
nor would it any of the 480 held-out ones.

- 85 of 001 Table 2's 96 surfaces meet 1e-2 on the 12 held out; on 48 held out (the 12 and 36 more of
  the same seed, analysed once outside this script) 88 of 96, as the 30 Latin-hypercube vehicles with
  interpolating surfaces gave (the shipped model before; 86 of 96 on the 12).
- 001 Fig. 3's surface (L/q, Mach 0.3, (0, 0)): 1.4e-3 on the 12; on the three sets of 48 random vehicles
  measured, 2.4e-3, 3.3e-3 and 2.7e-3 (before: 1.01e-2, 5.0e-3, 8.1e-3).
- Supersonic (Mach 1.5–6, inclination methods): 70 of 72 on the 12 (D/q at (0, −8°), Mach 5 and 6:
  1.2e-2, 1.6e-2), all 48 of Table 2's on the 48.
- Subsonic and transonic (0.3–1.1, panel method), on the 12: 39 of 48 meet; the misses are L/q at Mach
  0.9 α = 4°, D/q at 0.7 α = 8° and 0.9 α = 4°, 8° and (0, −8°), M/q at 0.7 and 0.9 α = 4°, 8°
  (1.05e-2 – 1.04e-1). The worst on the 48 is D/q at Mach 0.9, α = 8°: 7.1e-2 (2.7e-2 the worst before,
  L/q at 0.7 (0, −8°)).
- Tried and not shipped (the same 48 held out; Fig. 3's surface on the three 48s; the worst of the Mach 4
  test of tests/validation): 15 + 3 × 5 interpolating, 84 of 96, Fig. 3 6.0e-3 – 8.4e-3; 15 + 3 × 5 with
  the ridge everywhere, 85, 2.5e-3 – 3.6e-3, Mach 4 4.0e-3; 15 + 3 × 5 with the ridge up to Mach 1.1, 87,
  1.9e-3 – 2.4e-3, but Mach 4 1.5e-2 (M/q at (0, −8°)); 20 + 1 × 10, 85 (Mach 1.5–6: 45 of 48). The
  infill seeks the box's edges; 20 starting vehicles keep its interior covered.
- Before, on the family's union mesh (16 around, panel size from the perimeter): 8 of 48 met (D/q
  only), Fig. 3's surface 2.85e-2, α = 4°, 8° L/q and M/q 0.27 – 1.3. Measured causes, at Mach 0.3,
  α = 8°, in 1-D sweeps about the box's centre: the hull's along count (length / panel size) changing
  with w_f, h_f, θ_f (M/q stepped by 0.32 m³ at one change); the union re-triangulating the wing's
  overlapping strips (M/q 0.19 m³ step in Λ); the wing root's cut through hull stations fixed in x as
  c_w moved (M/q wobbling 0.05 m³ about a cubic in c_w, with the stations' period); and, with 16 panels
  around, the base's lower corner edges turning "spanwise" at h_f 0.26 m and shedding a base wake
  (M/q −0.8 m³). Before the jump cut on union meshes 2 of 48 met and Fig. 3's surface was at 0.16.
- The elevon on the loft wing (a kink at the hinge, not the family's overlapping strip) is less
  effective subsonically: the (0, −8°) − (0, 0) increments of L/q, M/q are 0.63 – 0.81 of the family
  mesh's at Mach 0.3 – 1.1 (mean over the samples), of D/q 0.38 – 0.52.

What made the supersonic surfaces meet 1e-2 (the previous version of this example, 25 samples at Mach
3–6: D/q 2.6e-2 – 3.6e-1, α = 0 L/q and M/q 1.8e-2 – 4.6e-2): the fuselage's around-section count fixed
for every sample (XVMesh; a fixed panel size stepped D/q by 1.2 % where w_f crossed a rounding
boundary), the intakes flow-through as in the vehicle file (a solid intake face carried most of the
drag, constant over the box), the turbulent build-up for skin friction (Eckert's local friction hopped
with the stagnation panel), the engines' depth as a sixth input (the boxes' kink between ramp and flat
bottom), the sampled box kept clear of the family's other kinks (ramp cap, nose radius, engine width),
and the surfaces fitted about their mean.

Model checks (Table 3 two-engine vehicle): max L/D over α 0–8° at Mach 3, 4, 5: 4.05, 4.18, 4.27 (001:
about 4); between grid points against the analysis (α 2°, 6°; δ_e −4°; measured on the model before the
infill, not again since): L/q and D/q within 1–5 % at
Mach 1.75–4.5, 14 % at Mach 1.3 (the regime switch at 1.2); M/q off by up to 0.05 m³ at α = 2° (001's
quadratic in α through 0, 4, 8°).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from reentry.mdo.surrogates import infill, latin_hypercube, nmse
from reentry.mdo.xv_aero import (
    XV_ALPHA_ELEVON_DEG,
    XV_INPUTS,
    XV_MACH,
    XV_MODEL_MACH,
    XV_OUTPUTS,
    XV_SMOOTHED_UP_TO_MACH,
    XV_SUBSONIC_MESH,
    XVMesh,
    fit_xv_model,
    xv_engine_depth,
    xv_forces,
    xv_screen,
)

#: the sampled box at l_f = 10 m around 001 Table 3's optima scaled to 10 m (w_f 1.50/1.59, h_f 0.30,
#: θ_f 3°, c_w 2.50, Λ 53.3°/55.7°). Inside it the family has no kink of its own: θ_f ≥ 2.5° with
#: h_f ≤ 0.48 keeps the ramp (0.5 h_f / tan θ_f ≤ 5.5 m) below its 0.6 l_f cap, the nose radius is then
#: 0.1 h_f, and w_f ≥ 1.35 m keeps the two 0.393 m² engine boxes at their own aspect (width
#: min(√A, 0.95 w_f / 2)). c_w 2.1–2.9, 001's four optima (all 2.50 at 10 m) in the middle: from 3.0 m
#: the wing root's trailing edge (0.6 l_f + c_w) lies behind the tails' leading edge (their root chord
#: grows with c_w; 0.13 m ahead of it at 2.9), the two cut the same hull stations, and the panel
#: method's L/q at α = 0 jumped by up to 0.023 m² between c_w steps of 0.02 m, a quarter of its
#: standard deviation over the box (1-D sweep about the box's centre). The box was 2.1–3.2.
LOWER = np.array([1.35, 0.26, 2.5, 2.1, 45.0])
UPPER = np.array([2.10, 0.46, 5.0, 2.9, 62.0])
MACH = XV_MODEL_MACH


def model_surface_at(rs, p):
    """A surface of the model at vehicles p (n, 5): its sixth input, the engine depth, derived."""
    if rs.lower.size == p.shape[1]:
        return rs(p)
    return rs(np.column_stack([p, xv_engine_depth(p[:, 1], p[:, 2])]))


def fit_model(train, forces, args, notes: str = ""):
    """The model's surfaces: ridge-smoothed up to :data:`XV_SMOOTHED_UP_TO_MACH` (not with
    ``--no-smoothing``), interpolating above."""
    smooth = None if args.no_smoothing else XV_SMOOTHED_UP_TO_MACH
    return fit_xv_model(train, forces, LOWER, UPPER, MACH, notes=notes, smoothed_up_to_mach=smooth)


def arrange_samples(args, meshes):
    """001's optimized arrangement of the samples: ``--initial`` Latin-hypercube vehicles, then rounds of
    ``--batch`` more, each where the surfaces fitted so far are least determined by their samples
    (:func:`reentry.mdo.surrogates.infill` over all the model's surfaces, among ``--candidates`` random
    vehicles), until ``--samples``. Returns the vehicles (n, 5) and their analysis."""
    train = latin_hypercube(args.initial, LOWER, UPPER, seed=3)
    forces = xv_forces(train, MACH, XV_ALPHA_ELEVON_DEG, **meshes)
    rng = np.random.default_rng(5)
    while train.shape[0] < args.samples:
        model = fit_model(train, xv_screen(forces)[0], args)
        surfaces = [rs for per_output in model.surfaces for per_mach in per_output for rs in per_mach]
        cand = rng.uniform(LOWER, UPPER, (args.candidates, 5))
        n = min(args.batch, args.samples - train.shape[0])
        new = cand[infill(surfaces, np.column_stack([cand, xv_engine_depth(cand[:, 1], cand[:, 2])]), n)]
        more = xv_forces(new, MACH, XV_ALPHA_ELEVON_DEG, **meshes)
        train = np.vstack([train, new])
        forces = {k: np.concatenate([forces[k], more[k]]) for k in XV_OUTPUTS}
        print(f"infill: {n} vehicles added, {train.shape[0]} samples", flush=True)
    return train, forces


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=30)
    ap.add_argument("--held-out", type=int, default=12)
    ap.add_argument("--initial", type=int, default=20, help="Latin-hypercube samples before the infill")
    ap.add_argument("--batch", type=int, default=5, help="samples added per infill round")
    ap.add_argument("--candidates", type=int, default=4000, help="random candidates per infill round")
    ap.add_argument(
        "--no-smoothing",
        action="store_true",
        help="interpolating surfaces (no ridge chosen by leave-one-out)",
    )
    ap.add_argument("--around", type=int, default=XVMesh().around_panels, help="fuselage panels around")
    ap.add_argument("--wing-resolution", type=int, default=XVMesh().wing_resolution)
    ap.add_argument("--subsonic-around", type=int, default=XV_SUBSONIC_MESH.around_panels)
    ap.add_argument("--subsonic-wing-resolution", type=int, default=XV_SUBSONIC_MESH.wing_resolution)
    ap.add_argument(
        "--airframe-panels", type=int, nargs=2, default=XV_SUBSONIC_MESH.airframe_panels,
        help="the panel method's airframe: fuselage panels around, along (XVMesh.airframe_panels)",
    )  # fmt: skip
    ap.add_argument("-o", "--output", default=None, help="write the fitted model (JSON) here")
    ap.add_argument("--forces", default=None, help="keep the analysis here (.npz); reused when it exists")
    args = ap.parse_args()
    if not (3 <= args.initial <= args.samples and args.batch >= 1 and args.candidates >= args.batch):
        ap.error("need 3 <= --initial <= --samples, --batch >= 1 and --candidates >= --batch")
    meshes = {
        "mesh": XVMesh(args.around, args.wing_resolution),
        "subsonic_mesh": XVMesh(
            args.subsonic_around, args.subsonic_wing_resolution, airframe_panels=tuple(args.airframe_panels)
        ),
    }

    t0 = time.perf_counter()
    test = np.random.default_rng(4).uniform(LOWER, UPPER, (args.held_out, 5))
    if args.forces and Path(args.forces).exists():
        with np.load(args.forces) as z:
            assert np.array_equal(z["test"], test), "other held-out samples"
            train = z["train"]
            f_train = {k: z["train " + k] for k in XV_OUTPUTS}
            f_test = {k: z["test " + k] for k in XV_OUTPUTS}
    else:
        train, f_train = arrange_samples(args, meshes)
        f_test = xv_forces(test, MACH, XV_ALPHA_ELEVON_DEG, **meshes)
        if args.forces:
            data = {"train " + k: v for k, v in f_train.items()} | {"test " + k: v for k, v in f_test.items()}
            np.savez(args.forces, train=train, test=test, **data)
    t1 = time.perf_counter()
    box = dict(zip(XV_INPUTS, zip(LOWER.tolist(), UPPER.tolist(), strict=True), strict=True))
    notes = (
        f"xv_response_surfaces.py: {args.initial} Latin-hypercube samples (seed 3), then infill to "
        f"{train.shape[0]} in batches of {args.batch} ({args.candidates} candidates a round, seed 5) in "
        f"{box}, meshes {meshes}; "
        + (
            "interpolating"
            if args.no_smoothing
            else f"ridge by leave-one-out up to Mach {XV_SMOOTHED_UP_TO_MACH}"
        )
    )
    f_train, screened = xv_screen(f_train)
    _, screened_test = xv_screen(f_test)  # counted only: the held-out error is on every analysed cell
    model = fit_model(train, f_train, args, notes=notes)
    t2 = time.perf_counter()
    print(f"inputs {XV_INPUTS}; {args.samples} samples, {args.held_out} held out; meshes {meshes}")
    print(
        f"aerodynamics and infill {t1 - t0:.0f} s ({2 * (args.samples + args.held_out)} meshes), "
        f"fit {t2 - t1:.1f} s"
    )
    cells = screened[0].size
    print(
        f"screened (xv_screen): {int(screened[0].sum())} of {cells * args.samples} training and "
        f"{int(screened_test[0].sum())} of {cells * args.held_out} held-out (vehicle, Mach, point) cells "
        "(would be; the held-out error is on all of them)"
    )
    head = f"{'output':>6} {'Mach':>5} {'alpha':>5} {'d_e':>5} {'NMSE':>9} {'std':>9} {'mean':>9}"
    print(f"{head} {'n':>3} {'test':>4}  widths beta_j")
    errors = np.empty((3, len(MACH), 4))
    for o, key in enumerate(XV_OUTPUTS):
        for k, m in enumerate(MACH):
            for j, (a, d) in enumerate(XV_ALPHA_ELEVON_DEG):
                rs = model.surfaces[o][k][j]
                y = f_test[key][:, k, j]
                ok = np.isfinite(y)
                errors[o, k, j] = e = nmse(model_surface_at(rs, test[ok]), y[ok])
                row = (
                    f"{key:>6} {m:>5g} {a:>5g} {d:>5g} {e:>9.2e} {np.std(y[ok]):>9.3g} {np.mean(y[ok]):>9.4g}"
                )
                n = rs.centres.shape[0]
                print(f"{row} {n:>3d} {int(ok.sum()):>4d}  {np.array2string(rs.widths, precision=2)}")
    table2 = [MACH.index(m) for m in XV_MACH]
    e96 = errors[:, table2]
    print(
        f"\n{int(np.sum(e96 < 1e-2))} of {e96.size} surfaces at 001 Table 2's Mach numbers meet NMSE < 1e-2"
    )
    extra = int(np.sum(errors < 1e-2)) - int(np.sum(e96 < 1e-2))
    print(f"(and {extra} of {errors.size - e96.size} at Mach 1.5, 2)")
    for o, key in enumerate(XV_OUTPUTS):
        for name, cols in (("subsonic/transonic", slice(0, 4)), ("supersonic", slice(4, None))):
            e = errors[o, cols]
            met = int(np.sum(e < 1e-2))
            print(f"{key} {name}: held-out NMSE {e.min():.2e} – {e.max():.2e}, {met} of {e.size} met")
    if args.output:
        model.save(args.output)
        print(f"model written to {args.output}")


if __name__ == "__main__":
    main()
