"""The inlined build of the flight kernels (``REENTRY_JIT_INLINE=always``, the default: what users run
and the benchmarks time) flies bit for bit as the build the suite compiles (``never``: the helpers as
calls, tests/conftest.py): the compiled adaptive DOP853 path of ``simulate`` on the 003 guided and the
002 α 50° cases, the compiled RK4 flight and the compiled Monte Carlo batch of the 003 entry. The
inlined build runs in a subprocess on the sources' own numba cache (compiling it costs ~55 CPU-s on a
cold cache: marked slow, run by ``make test-slow``).

Run as a script it prints the final states of those flights as JSON (exact: floats as repr)."""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

CASES = Path(__file__).resolve().parents[2] / "examples" / "cases"


def _finals() -> dict:
    from reentry.cases.flight import flight_setup
    from reentry.config import load_case
    from reentry.trajectory import jit, simulate
    from reentry.trajectory.fast import fast_simulate
    from reentry.trajectory.montecarlo import Dispersions, monte_carlo

    def flight(name):
        return flight_setup(load_case(CASES / name), CASES, name)[2]

    out = {"inline": jit.INLINE}
    for name in ("entry_003_guided.toml", "entry_002_alpha50.toml"):
        fi = flight(name)
        t = simulate(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, fi.options)
        out[name] = [float(t.time[-1]), float(t.radius[-1]), float(t.speed[-1]), float(t.heading[-1]),
                     float(t.latitude[-1]), len(t.time)]  # fmt: skip
    fi = flight("entry_003_guided.toml")
    o = fi.options
    t = fast_simulate(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, 1.0, o.gravity)
    out["rk4"] = [float(t.time[-1]), float(t.radius[-1]), float(t.speed[-1]), float(t.latitude[-1])]
    disp = Dispersions(speed=5.0, flight_path_angle=math.radians(0.05), drag=0.05, density=0.15)
    mc = monte_carlo(fi.model, fi.initial, fi.guidance, 8, disp, 1, fi.planet, fi.atmosphere, fi.stop, 1.0,
                     o.gravity, o.rotation, fi.heating)  # fmt: skip
    out["monte_carlo"] = [mc.final_time.tolist(), mc.crossrange.tolist(), mc.peak_heat_flux.tolist()]
    return out


@pytest.mark.slow
def test_the_inlined_build_flies_bit_for_bit_as_the_suites():
    here = json.loads(json.dumps(_finals()))  # as the subprocess's: floats through their repr, exactly
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "REENTRY_JIT_INLINE")}
    run = subprocess.run([sys.executable, __file__], env=env, capture_output=True, text=True, check=True)
    inlined = json.loads(run.stdout.strip().splitlines()[-1])
    assert here.pop("inline") == os.environ.get("REENTRY_JIT_INLINE", "always")
    assert inlined.pop("inline") == "always"
    assert inlined == here


def test_an_unknown_inlining_setting_is_refused_by_name(monkeypatch):
    import importlib

    from reentry.errors import InputError
    from reentry.trajectory import jit

    monkeypatch.setenv("REENTRY_JIT_INLINE", "sometimes")
    with pytest.raises(InputError, match=r"REENTRY_JIT_INLINE.*'sometimes'"):
        importlib.reload(jit)
    monkeypatch.undo()
    assert importlib.reload(jit).INLINE == os.environ.get("REENTRY_JIT_INLINE", "always")


if __name__ == "__main__":
    print(json.dumps(_finals()))
