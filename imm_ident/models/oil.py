r"""Hydraulic oil: bulk modulus, density and the three-region cavitation model.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001),
    Sec. 3.2.1, eq. (6).
[2] Kemmetmüller, Kugi et al., the phenomenological fluid models cited by [1] as
    [55]-[57]; [1] gives no equations for the mixture and gas regions. The ones below
    are this project's, written out in docs/models-servo.md: a vapour/gas volume
    fraction that is a smoothstep in p between the two vapour pressures, ideal gas
    (polytropic) below the lower one.

All pressures absolute [Pa]. The bulk modulus polynomial is in absolute pressure
(project convention).

Regions, with p_u = vapour_pressure_upper, p_l = vapour_pressure_lower:

- liquid, p >= p_u: beta_L(p) = beta0 + beta1 p + beta2 p^2, rho_L(p) from eq. (6)
  integrated from rho(p0) = rho0;
- mixture, p_l < p < p_u: rho = (1 - a) rho_L(p) + a rho_G(p), a = 3 s^2 - 2 s^3,
  s = (p_u - p) / (p_u - p_l); beta = rho / (d rho / d p) so that eq. (6) holds exactly;
- gas, p <= p_l: rho_G(p) = rho_gl (p / p_l)^(1/kappa), beta = kappa p.

rho and beta are continuous at p_u and p_l (da/dp = 0 at both ends), rho -> 0 and
beta -> 0 as p -> 0, so a closed volume that loses mass approaches p = 0 and never
goes below it.
"""

from __future__ import annotations

import numpy as np


# ambient (= tank) pressure [Pa, absolute] where the profile gives none: sea level (logs.md)
AMBIENT_PRESSURE = 101325.0


def bulk_modulus(p, beta0, beta1, beta2):
    r"""Pressure-dependent bulk modulus of the liquid oil (Sec. 3.2.1, Fig. 3 of [1]).

    .. math:: \beta(p) = \beta_0 + \beta_1 p + \beta_2 p^2

    Parameters
    ----------
    p : pressure [Pa, absolute]
    beta0 : bulk modulus at p = 0 [Pa]
    beta1 : slope [1]
    beta2 : curvature [1/Pa]

    Returns
    -------
    beta : bulk modulus [Pa]
    """
    p = np.asarray(p, dtype=float)
    return beta0 + beta1 * p + beta2 * p * p


def compressibility_integral(p, beta0, beta1, beta2, p0):
    r"""Closed form of :math:`\int_{p_0}^{p} \mathrm{d}p' / \beta(p')` for the quadratic beta.

    Written so that it stays accurate as beta2 -> 0 and beta1 -> 0 (no cancellation).
    Valid while beta > 0 between p0 and p.

    Parameters
    ----------
    p : pressure [Pa, absolute]
    beta0, beta1, beta2 : bulk modulus polynomial [Pa], [1], [1/Pa]
    p0 : reference pressure [Pa, absolute]

    Returns
    -------
    ln(rho(p) / rho(p0)) [1]
    """
    p = np.asarray(p, dtype=float)
    a, b, c = float(beta0), float(beta1), float(beta2)
    if c == 0.0:
        if b == 0.0:
            return (p - p0) / a
        return np.log1p(b * (p - p0) / (a + b * p0)) / b
    disc = b * b - 4.0 * a * c
    if disc > 0.0:
        s = np.sqrt(disc) if b >= 0.0 else -np.sqrt(disc)
        r1 = 2.0 * a / (b + s)  # = (b - s) / (2 c), written without cancellation
        t1 = np.log1p((p - p0) / (p0 + r1))
        t2 = np.log1p(2.0 * c * (p - p0) / (2.0 * c * p0 + b + s))
        return (t1 - t2) / s
    if disc < 0.0:
        q = np.sqrt(-disc)
        return 2.0 / q * (np.arctan((2.0 * c * p + b) / q) - np.arctan((2.0 * c * p0 + b) / q))
    return 2.0 / (2.0 * c * p0 + b) - 2.0 / (2.0 * c * p + b)


def density(p, rho0, beta0, beta1, beta2, p0):
    r"""Density of the liquid oil, eq. (6) of [1] integrated from rho(p0) = rho0.

    .. math:: \frac{\partial\varrho}{\partial p} = \frac{\varrho}{\beta(p)}
              \;\Rightarrow\; \varrho(p) = \varrho_0
              \exp\Big(\int_{p_0}^{p}\frac{\mathrm{d}p'}{\beta_0+\beta_1p'+\beta_2p'^2}\Big)

    Parameters
    ----------
    p : pressure [Pa, absolute]
    rho0 : density at p0 [kg/m^3]
    beta0, beta1, beta2 : bulk modulus polynomial [Pa], [1], [1/Pa]
    p0 : ambient pressure [Pa]

    Returns
    -------
    rho : density [kg/m^3]
    """
    return rho0 * np.exp(compressibility_integral(p, beta0, beta1, beta2, p0))  # eq. (6)


def oil_properties(p, rho0, beta0, beta1, beta2, p0, p_vap_u, p_vap_l, rho_gas_l, kappa=1.0):
    r"""Density and effective bulk modulus over liquid, mixture and gas, Sec. 3.2.1 of [1].

    .. math::
        \varrho &= (1 - a)\varrho_L(p) + a\,\varrho_G(p), \quad
        a = 3s^2 - 2s^3, \quad s = \mathrm{clip}\Big(\frac{p_{vap,u} - p}{p_{vap,u} - p_{vap,l}}, 0, 1\Big)\\
        \varrho_G &= \varrho_{gl}\,(p / p_{vap,l})^{1/\kappa}, \quad
        \beta = \varrho \Big/ \frac{\mathrm{d}\varrho}{\mathrm{d}p}

    which gives beta = beta_L(p) in the liquid (a = 0) and beta = kappa p in the gas
    (a = 1), and eq. (6) everywhere. See the module docstring and
    docs/models-servo.md for the choice of a(p).

    Parameters
    ----------
    p : pressure [Pa, absolute], >= 0
    rho0 : liquid density at p0 [kg/m^3]
    beta0, beta1, beta2 : liquid bulk modulus polynomial [Pa], [1], [1/Pa]
    p0 : ambient pressure [Pa]
    p_vap_u : upper vapour pressure, liquid above [Pa]
    p_vap_l : lower vapour pressure, all gas below [Pa]
    rho_gas_l : gas density at p_vap_l [kg/m^3]
    kappa : polytropic exponent of the gas, 1 isothermal, 1.4 isentropic air [1]

    Returns
    -------
    rho : density [kg/m^3]
    beta : effective bulk modulus [Pa]
    """
    p = np.maximum(np.asarray(p, dtype=float), 0.0)
    rho_L = density(p, rho0, beta0, beta1, beta2, p0)
    beta_L = bulk_modulus(p, beta0, beta1, beta2)
    rho_G = rho_gas_l * (p / p_vap_l) ** (1.0 / kappa)
    width = p_vap_u - p_vap_l
    s = np.clip((p_vap_u - p) / width, 0.0, 1.0)
    a = s * s * (3.0 - 2.0 * s)  # vapour/gas volume fraction
    da_dp = -6.0 * s * (1.0 - s) / width
    rho = (1.0 - a) * rho_L + a * rho_G
    with np.errstate(divide="ignore", invalid="ignore"):
        drho_G = np.where(p > 0.0, rho_G / (kappa * p), 0.0)
        drho = (1.0 - a) * rho_L / beta_L + a * drho_G + da_dp * (rho_G - rho_L)
        beta = np.where(p > 0.0, rho / drho, 0.0)
    beta = np.where(s <= 0.0, beta_L, np.where(s >= 1.0, kappa * p, beta))
    return rho, beta


def liquid_pressure_from_density(rho, rho0, beta0, beta1, beta2, p0):
    r"""Inverse of `density`: the pressure at which the liquid has density rho.

    Closed form of eq. (6) integrated (see `compressibility_integral`) solved for p;
    e.g. for beta2 = 0: :math:`p = p_0 + (\beta_0 + \beta_1 p_0)(e^{\beta_1 F} - 1)/\beta_1`
    with :math:`F = \ln(\varrho/\varrho_0)`.

    Parameters
    ----------
    rho : density [kg/m^3]
    rho0, beta0, beta1, beta2, p0 : as `density`

    Returns
    -------
    p : pressure [Pa, absolute]
    """
    F = np.log(np.asarray(rho, dtype=float) / rho0)
    a, b, c = float(beta0), float(beta1), float(beta2)
    if c == 0.0:
        if b == 0.0:
            return p0 + a * F
        return p0 + (a + b * p0) * np.expm1(b * F) / b
    disc = b * b - 4.0 * a * c
    if disc > 0.0:
        s = np.sqrt(disc) if b >= 0.0 else -np.sqrt(disc)
        r1 = 2.0 * a / (b + s)
        A1 = p0 + r1
        D0 = b + s - 2.0 * c * r1
        Em1 = np.expm1(s * F)
        return (Em1 * A1 * (b + s) + p0 * D0) / (D0 - 2.0 * c * Em1 * A1)
    if disc < 0.0:
        q = np.sqrt(-disc)
        return (q * np.tan(0.5 * q * F + np.arctan((2.0 * c * p0 + b) / q)) - b) / (2.0 * c)
    return (2.0 / (2.0 / (2.0 * c * p0 + b) - F) - b) / (2.0 * c)


def pressure_from_density(rho, rho0, beta0, beta1, beta2, p0, p_vap_u, p_vap_l, rho_gas_l, kappa=1.0):
    """Inverse of `oil_properties`' density over the three regions [Pa, absolute].

    Liquid and gas in closed form, the mixture by safeguarded Newton iteration (rho(p)
    increases strictly there). Used by the simulator, whose states are the oil masses
    in the chamber and the supply line (so that mass is conserved exactly and the
    pressure can never become negative).

    Parameters
    ----------
    rho : density [kg/m^3], >= 0
    others : as `oil_properties`

    Returns
    -------
    p : pressure [Pa, absolute], >= 0
    """
    rho = np.maximum(np.asarray(rho, dtype=float), 0.0)
    rho_u = float(density(p_vap_u, rho0, beta0, beta1, beta2, p0))
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.where(rho >= rho_u, liquid_pressure_from_density(np.maximum(rho, rho_u), rho0, beta0, beta1, beta2, p0), p_vap_l * (np.minimum(rho, rho_gas_l) / rho_gas_l) ** kappa)
    mix = (rho < rho_u) & (rho > rho_gas_l)
    if np.any(mix):
        target = rho[mix]
        lo = np.full(target.shape, float(p_vap_l))
        hi = np.full(target.shape, float(p_vap_u))
        x = p_vap_l + (target - rho_gas_l) / (rho_u - rho_gas_l) * (p_vap_u - p_vap_l)
        for _ in range(60):
            r, beta = oil_properties(x, rho0, beta0, beta1, beta2, p0, p_vap_u, p_vap_l, rho_gas_l, kappa)
            lo = np.where(r < target, x, lo)
            hi = np.where(r >= target, x, hi)
            xn = x - (r - target) * beta / r
            x = np.where((xn > lo) & (xn < hi), xn, 0.5 * (lo + hi))
            if np.all(hi - lo < 1e-9 * hi) or np.all(np.abs(r - target) <= 1e-14 * target):
                break
        p = p.copy()
        p[mix] = x
    return p
