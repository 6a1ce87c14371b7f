"""Passive soil resistance on a vertical blade in a level, cohesionless bed: the factor N_gamma
of the fundamental earthmoving equation (Reece 1964; McKyes 1985, "Soil Cutting and Tillage",
ch. 4), P = gamma d^2 N_gamma w + q d N_q w, P the resultant soil force on the blade, inclined
at the soil-blade friction delta to the blade's normal: H = P cos(delta), V = P sin(delta).

Two solutions of the same failure, both for a blade at rake angle 90 deg:
  wedge_n_gamma      McKyes's planar wedge: N_gamma minimised over the failure plane's angle
                     beta (equal to Coulomb's passive coefficient over two);
  log_spiral_n_gamma the failure surface of Hettiaratchi and Reece (Hettiaratchi, Witney and
                     Reece 1966; Hettiaratchi and Reece 1974): a logarithmic spiral from the
                     blade's tip joined to a straight Rankine passive zone at the surface,
                     minimised over the trial surfaces by moment equilibrium about the
                     spiral's centre (Terzaghi 1943's method). Below the planar wedge when
                     delta > 0, equal to Rankine's Kp / 2 when delta = 0.
Angles in degrees at the interface, radians inside."""

import math


def rankine_kp(phi_deg):
    s = math.sin(math.radians(phi_deg))
    return (1.0 + s) / (1.0 - s)


def wedge_n_gamma(phi_deg, delta_deg, steps=20000):
    """McKyes's N_gamma for a vertical blade: (cot beta) / (2 (cos(90+delta) + sin(90+delta) cot(beta+phi))),
    its minimum over beta in (0, 90 - phi)."""
    phi, delta = math.radians(phi_deg), math.radians(delta_deg)
    best = math.inf
    for k in range(1, steps):
        beta = k / steps * (math.pi / 2 - phi)
        den = 2.0 * (-math.sin(delta) + math.cos(delta) / math.tan(beta + phi))
        if den > 0.0:
            best = min(best, (1.0 / math.tan(beta)) / den)
    return best


def coulomb_kp(phi_deg, delta_deg):
    """Coulomb's passive coefficient (total force) for a vertical wall and a level surface."""
    phi, delta = math.radians(phi_deg), math.radians(delta_deg)
    root = math.sqrt(math.sin(phi + delta) * math.sin(phi) / math.cos(delta))
    return math.cos(phi) ** 2 / (math.cos(delta) * (1.0 - root) ** 2)


def _spiral_blade_force(phi, delta, x_f, s, n=100):
    """P / (gamma d^2) of one trial surface for a blade of unit depth d (tip B at (0, -1), top A at
    (0, 0), soil at x > 0): the Rankine zone's inner slip line rises from D to F = (x_f, 0) at
    theta = 45 - phi/2 up-left; the spiral's centre O lies on that line s above F (s < 0: below);
    the spiral runs from B to the ray O->D. None when the geometry is not admissible."""
    theta = math.pi / 4 - phi / 2
    ox, oz = x_f - s * math.cos(theta), s * math.sin(theta)
    rb = math.hypot(0.0 - ox, -1.0 - oz)
    ang_b = math.atan2(-1.0 - oz, 0.0 - ox)
    ang_d = -theta  # the ray from O to D points down-right at theta
    omega = ang_d - ang_b
    if omega <= 0.0 or omega > math.pi:
        return None
    pts = []
    for k in range(n + 1):
        a = ang_b + omega * k / n
        r = rb * math.exp((a - ang_b) * math.tan(phi))
        pts.append((ox + r * math.cos(a), oz + r * math.sin(a)))
    dx, dz = pts[-1]
    if dz >= 0.0 or dx <= 0.0 or any(z > 0.0 or x < -1e-12 for x, z in pts):
        return None
    h = -dz
    # the mass A B (spiral) D D' A: polygon area and centroid (shoelace)
    poly = [(0.0, 0.0)] + pts + [(dx, 0.0)]
    area = cx = cz = 0.0
    for (x1, z1), (x2, z2) in zip(poly, poly[1:] + poly[:1]):
        c = x1 * z2 - x2 * z1
        area += c
        cx += (x1 + x2) * c
        cz += (z1 + z2) * c
    area *= 0.5
    if area <= 0.0:
        return None
    cx, cz = cx / (6 * area), cz / (6 * area)

    def moment(px, pz, fx, fz):
        return (px - ox) * fz - (pz - oz) * fx

    m_weight = moment(cx, cz, 0.0, -area)
    m_rankine = moment(dx, -2.0 * h / 3.0, -0.5 * rankine_kp(math.degrees(phi)) * h * h, 0.0)
    # the blade's force on the soil, unit magnitude: forward and down (the soil rises along it)
    m_unit = moment(0.0, -2.0 / 3.0, math.cos(delta), -math.sin(delta))
    if abs(m_unit) < 1e-12:
        return None
    p = -(m_weight + m_rankine) / m_unit
    return p if p > 0.0 else None


def log_spiral_n_gamma(phi_deg, delta_deg):
    """N_gamma (P = gamma d^2 N_gamma w) of the log-spiral failure: the least blade force over the
    trial surfaces (a grid, refined twice about its best point)."""
    phi, delta = math.radians(phi_deg), math.radians(delta_deg)
    best, arg = math.inf, None
    lo_f, hi_f, lo_s, hi_s = 0.05, 6.0, -3.0, 30.0
    for _ in range(4):
        for i in range(41):
            x_f = lo_f + (hi_f - lo_f) * i / 40
            for j in range(41):
                s = lo_s + (hi_s - lo_s) * j / 40
                p = _spiral_blade_force(phi, delta, x_f, s)
                if p is not None and p < best:
                    best, arg = p, (x_f, s)
        if arg is None:
            break
        wf, ws = (hi_f - lo_f) / 10, (hi_s - lo_s) / 10
        lo_f, hi_f = max(1e-3, arg[0] - wf), arg[0] + wf
        lo_s, hi_s = arg[1] - ws, arg[1] + ws
    return best
