"""The identity of the cross moduli, A2 = (3/2) A1 + sigma_dev^s, on the probes of a shear path.

At an equilibrium it is exact for the Hessian route's tangent (docs/model.md,
"The cross moduli"). The base states are relaxed to r_F <= tau only, and a
residual force of relative size tau shifts each stress and stiffness sum by a
relative amount of order tau, so the residual is of order tau P; the factor 10
covers that order-one constant (at most 1.6 in the 72 probes of the reduced
reproduction, 0.99 in the 192 of the full scale; docs/reproduction.md).
"""
import numpy as np


def check_cross_moduli_identity(test, probes, tau, where):
    """Asserts the identity to 10 tau P on every row of `probes` (a run file's or a reproduction record's
    probes/ group), and that some probe's stress term is large enough to test it; returns the number of rows."""
    a1, a2 = probes["moduli_hessian"][:, 1], probes["moduli_hessian"][:, 2]
    stress = probes["stress_dev_signed"][()]
    residual = np.abs(a2 - 1.5 * a1 - stress)
    bound = 10 * tau * probes["pressure"][()]
    test.assertTrue(np.all(residual <= bound), f"{where}: {residual / bound}")
    test.assertTrue(np.any(np.abs(stress) > 100 * bound), f"{where}: a stress term too small to test")
    return len(a1)
