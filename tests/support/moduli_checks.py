"""Checks of a shear path's probes that need no second run: the identity of the cross moduli, and the
agreement of the probe route with the Hessian route.

Both read a run file's or a reproduction record's probes/ group; both are unit-free (moduli and pressure
in the same unit, Pa or k*).

The base states, and the probe's strained states, are relaxed to r_F <= tau only. A residual force of
relative size tau shifts each stress and stiffness sum by a relative amount of order tau: each stress is
off by c tau P, c of order one. The factor 10 below is the bound on that c (measured, over the probes of
docs/reproduction.md: for the identity, c at most 1.6 in the 72 probes of the reduced reproduction and 0.99
in the 192 of the full scale; for the routes' difference, 2 c at most 3.2 in the 45 reduced probes that
changed no contact and 1.84 in the 30 such full-scale probes).

* The identity A2 = (3/2) A1 + sigma_dev^s is exact for the Hessian route's tangent at an equilibrium
  (docs/model.md, "The cross moduli"), so its residual is one stress error: bound 10 tau P.
* The probe route's modulus is the difference of two relaxed stresses over the strain step e, so it is off
  by at most 2 c tau P / e; the Hessian route's tangent at the base state carries only the c tau P of the
  base state's stiffness sums, and the secant of the step differs from the tangent by O(e) relative (a
  contact that opens or closes in the step makes that difference O(1): only probes that changed no contact
  are compared). Bound: 20 tau P / e.
"""
import numpy as np


def check_cross_moduli_identity(test, probes, tau, where):
    """Asserts the identity to 10 tau P on every row of `probes`, and that some probe's stress term is large
    enough to test it; returns the number of rows."""
    a1, a2 = probes["moduli_hessian"][:, 1], probes["moduli_hessian"][:, 2]
    stress = probes["stress_dev_signed"][()]
    residual = np.abs(a2 - 1.5 * a1 - stress)
    bound = 10 * tau * probes["pressure"][()]
    test.assertTrue(np.all(residual <= bound), f"{where}: {residual / bound}")
    test.assertTrue(np.any(np.abs(stress) > 100 * bound), f"{where}: a stress term too small to test")
    return len(a1)


def check_probe_matches_hessian(test, probes, tau, amplitude, where):
    """Asserts |probe - Hessian| <= 20 tau P / e for each of B, A1, A2, G on every row of `probes` whose
    probe opened and closed no contact; returns the number of such rows (they may be none: the caller
    asserts how many it expects)."""
    changed = probes["contacts_opened"][()].sum(axis=1) + probes["contacts_closed"][()].sum(axis=1)
    unchanged = changed == 0
    difference = np.abs(probes["moduli"][()] - probes["moduli_hessian"][()])[unchanged]
    bound = (20 * tau * probes["pressure"][()] / amplitude)[unchanged]
    test.assertTrue(np.all(difference <= bound[:, None]), f"{where}: {difference / bound[:, None]}")
    return int(np.count_nonzero(unchanged))
