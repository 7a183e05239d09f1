# Table 2: overconstrained RRRS linkages (Section 3, Fig. 2).
# `published` is the Table 2 row as printed (a special placement); `derived` are the conditions of
# GENUINE motion re-derived from Eq. (25) (A = B = C = D = E = 0, or P = 0 / Q = 0 in the two
# degenerate cases); `idle_if` lists sub-families on which the closure holds but some hinge is
# locked (idle motion). A linkage is a member when every `derived` condition holds and no
# `idle_if` set does. Each condition is "lhs = rhs" (polynomial: + - * and integer powers) with the
# length dimension `dim` of its residual. Names (overcon_cli.model.rrrs.SYMBOLS): a13 a24 a35 a46
# a57 a68, zc, h = zc - a13, R = sqrt(xc^2 + yc^2), S24 C24 S46 C46. `keys` are what
# `synth-rrrs --set` may set (angles in degrees), `defaults` a genuinely mobile member. The
# derivation: docs/rrrs.md.
kind: rrrs_families
entries:
- id: bennett-spherical
  name: Bennett's spherical hybrid
  notation: ($$$)-($$$)
  source: Table 2 (row 1); Eq. (25) with a46 = 0
  published:
  - {expr: a24 = 0, dim: 1}
  - {expr: a46 = 0, dim: 1}
  - {expr: a35 = 0, dim: 1}
  - {expr: a13 = 0, dim: 1}
  - {expr: zc = a57, dim: 1}
  - {expr: R = a68, dim: 1}
  derived:
  - {expr: a24 = 0, dim: 1}
  - {expr: a46 = 0, dim: 1}
  - {expr: a35 = 0, dim: 1}
  - {expr: R**2 + h**2 = a57**2 + a68**2, dim: 2}
  idle_if:
  - - {expr: S24 = 0, dim: 0}
  - - {expr: S46 = 0, dim: 0}
  - - {expr: a68 = 0, dim: 1}
  - - {expr: R = 0, dim: 1}
  requires:
  - a68 > 0
  - R > 0
  - S24 != 0
  - S46 != 0
  - '|C24 h - a57 C46| < a68 |S46| + |S24| R'
  keys:
    a13: offset of link a24 on hinge 1 (moves the frame origin; any value)
    phi: azimuth of the S centre about hinge 1, degrees
    a57: offset of the S link on hinge 3 from the common point of the hinges
    a68: length of the S link (> 0)
    alpha24: twist hinge 1 -> 2, degrees (sin != 0)
    alpha46: twist hinge 2 -> 3, degrees (sin != 0)
    h: height of the S centre above the common point of the hinges (R = sqrt(a57^2 + a68^2 - h^2))
  defaults:
    a13: 0.3
    phi: 30.0
    a57: 0.5
    a68: 1.0
    alpha24: 40.0
    alpha46: 65.0
    h: 0.4
  note: All hinges meet in one point; the S centre keeps its distance sqrt(a57^2 + a68^2) from it. Two branches
    C57 = +-sqrt(1 - S57^2); at alpha46 = +-alpha24, R = a68, h = a57 (the printed placement with those twists)
    one of the two curves is the idle coaxial one.
- id: bennett-plano-spherical
  name: Bennett's plano-spherical hybrid
  notation: ($$$)-[$$$]
  source: Table 2 (row 2); Eq. (25) with S46 = 0
  published:
  - {expr: S24 = 0, dim: 0}
  - {expr: S46 = 0, dim: 0}
  - {expr: zc - a13 - a57 - a35 = 0, dim: 1}
  derived:
  - {expr: S24 = 0, dim: 0}
  - {expr: S46 = 0, dim: 0}
  - {expr: h = C24*(a35 + a57*C46), dim: 1}
  idle_if:
  - - {expr: a24 = 0, dim: 1}
  - - {expr: a46 = 0, dim: 1}
  - - {expr: a68 = 0, dim: 1}
  - - {expr: R = 0, dim: 1}
  requires:
  - a24, a46, a68, R > 0
  - 'the four-bar a24, a46, a68, R can move: |P| < 2 a46 a68 somewhere'
  keys:
    a13: offset of link a24 on hinge 1 (moves the frame origin; any value)
    phi: azimuth of the S centre about hinge 1, degrees
    a24: crank (hinge 1 -> 2, > 0)
    a35: offset on hinge 2
    a46: coupler (> 0)
    a57: offset on hinge 3
    a68: S link (> 0)
    R: distance of the S centre from hinge 1 (> 0)
    alpha24: 0 or 180 (hinge 2 parallel or anti-parallel to hinge 1)
    alpha46: 0 or 180 (hinge 3 parallel or anti-parallel to hinge 2)
  defaults:
    a13: 0.1
    phi: 30.0
    a24: 1.0
    a35: 0.2
    a46: 1.5
    a57: 0.3
    a68: 1.2
    R: 1.4
    alpha24: 0.0
    alpha46: 0.0
  note: Three parallel hinges (a planar four-bar) with the S centre in the plane of the S link; the printed row
    is alpha24 = alpha46 = 0, anti-parallel hinges work too (h = C24 (a35 + a57 C46)).
- id: harrisberger-sphero-orthogonal
  name: Harrisberger's sphero-orthogonal hybrid
  notation: ($$$)-<$$$$>
  source: Table 2 (row 3); Eq. (25) with C24 = C46 = 0
  published:
  - {expr: C24 = 0, dim: 0}
  - {expr: C46 = 0, dim: 0}
  - {expr: a13 = 0, dim: 1}
  - {expr: a35 = 0, dim: 1}
  - {expr: a46 = a24, dim: 1}
  - {expr: R = a68, dim: 1}
  - {expr: zc = a57, dim: 1}
  derived:
  - {expr: C24 = 0, dim: 0}
  - {expr: C46 = 0, dim: 0}
  - {expr: a35 = 0, dim: 1}
  - {expr: a46 = a24, dim: 1}
  - {expr: R = a68, dim: 1}
  - {expr: h = -a57*S24*S46, dim: 1}
  idle_if:
  - - {expr: a57 = 0, dim: 1}
  requires:
  - a24 > 0
  - a68 > 0
  - a57 != 0
  keys:
    a13: offset of link a24 on hinge 1 (moves the frame origin; any value)
    phi: azimuth of the S centre about hinge 1, degrees
    a24: link hinge 1 -> 2 (= a46, > 0)
    a57: offset on hinge 3 (!= 0)
    a68: S link (= R, > 0)
    alpha24: 90 or -90
    alpha46: 90 or -90
  defaults:
    a13: 0.0
    phi: 30.0
    a24: 1.0
    a57: 0.6
    a68: 1.3
    alpha24: 90.0
    alpha46: 90.0
  note: 'Eq. (25) gives h = +-a57; only h = -a57 S24 S46 moves genuinely. The printed placement (a13 = 0, z = a57
    with alpha24 = alpha46 = 90) puts hinge 3 on hinge 1 at alpha35 = 180: idle.'
- id: waldron-spherical-bennett
  name: Waldron's spherical-Bennett hybrid
  notation: ($$$)-{$$$}
  source: Table 2 (row 4); Eq. (25) with a35 = a57 = 0
  published:
  - {expr: a13 = 0, dim: 1}
  - {expr: a35 = 0, dim: 1}
  - {expr: a57 = 0, dim: 1}
  - {expr: zc = 0, dim: 1}
  - {expr: R*a24 = a46*a68, dim: 2}
  - {expr: a46*S24 = a24*S46, dim: 1}
  derived:
  - {expr: a35 = 0, dim: 1}
  - {expr: a57 = 0, dim: 1}
  - {expr: h = 0, dim: 1}
  - {expr: a46**2*S24**2 = a24**2*S46**2, dim: 2}
  - {expr: R*a24 = a46*a68, dim: 2}
  - {expr: R**2 + h**2 + a24**2 = a46**2 + a57**2 + a68**2, dim: 2}
  idle_if:
  - - {expr: S46*C24 = C46*S24, dim: 0}
  requires:
  - a24 > 0
  - S24 != 0
  - S46 != 0
  - sin(alpha46 - alpha24) != 0
  keys:
    a13: offset of link a24 on hinge 1 (moves the frame origin; any value)
    phi: azimuth of the S centre about hinge 1, degrees
    a24: Bennett link hinge 1 -> 2 (= a68, > 0)
    alpha24: Bennett twist hinge 1 -> 2, degrees (sin != 0)
    alpha46: Bennett twist hinge 2 -> 3, degrees (sin != 0, != alpha24)
  defaults:
    a13: 0.0
    phi: 30.0
    a24: 1.0
    alpha24: 40.0
    alpha46: 65.0
  note: The printed row omits C = 0 (r3 = 0), here (a46^2 - a24^2)(a68^2 - a24^2) = 0; without it the linkage is
    rigid. a68 = a24 is the Bennett linkage with the S centre at the foot of its fourth axis; a46 = a24 is the symmetric
    family with a57 = 0.
- id: new-symmetric
  name: New symmetric RRRS linkage
  notation: ($$$)-{$$$}
  source: Table 2 (row 5); Eq. (25) with a35 = 0, S46^2 = S24^2
  published:
  - {expr: a35 = 0, dim: 1}
  - {expr: a46 = a24, dim: 1}
  - {expr: zc = a57 + a13, dim: 1}
  - {expr: R*a24 = a46*a68, dim: 2}
  - {expr: a68**2*C24**2 = a24**2*C24**2 + a57**2*S24**2, dim: 2}
  derived:
  - {expr: a35 = 0, dim: 1}
  - {expr: a46 = a24, dim: 1}
  - {expr: R = a68, dim: 1}
  - {expr: S24*C46 + C24*S46 = 0, dim: 0}
  - {expr: h = a57*(C24*C46 - S24*S46), dim: 1}
  idle_if:
  - - {expr: C24 = 0, dim: 0}
    - {expr: a57 = 0, dim: 1}
  requires:
  - a24 > 0
  - a68 > 0
  - S24 != 0
  keys:
    a13: offset of link a24 on hinge 1 (moves the frame origin; any value)
    phi: azimuth of the S centre about hinge 1, degrees
    a24: link hinge 1 -> 2 (= a46, > 0)
    a57: offset on hinge 3
    a68: S link (= R, > 0, any value)
    alpha24: twist, degrees (sin != 0)
    alpha46: 180 - alpha24 (default) or -alpha24 (the same linkage with hinge 3 reversed)
  defaults:
    a13: 0.3
    phi: 30.0
    a24: 1.0
    a57: 0.6
    a68: 1.3
    alpha24: 40.0
  note: Genuine at alpha46 = 180 - alpha24 (h = -a57) or -alpha24 (h = a57), for any a68. The printed row (h = a57)
    moves genuinely only at alpha46 = -alpha24; at alpha46 = alpha24 it is idle.
- id: new-asymmetric
  name: New asymmetric RRRS linkage (Eq. 26)
  notation: ($$$)-{$$$}
  source: Table 2 (row 6); Eq. (26)
  published:
  - {expr: a35 = 0, dim: 1}
  - {expr: a46*S24 = a24*S46, dim: 1}
  - {expr: h*C24 = a57*C46, dim: 1}
  - {expr: R*a24 = a46*a68, dim: 2}
  - {expr: a68**2*C24**2 = a24**2*C24**2 + a57**2*S24**2, dim: 2}
  derived:
  - {expr: a35 = 0, dim: 1}
  - {expr: a46**2*S24**2 = a24**2*S46**2, dim: 2}
  - {expr: h*C24 = a57*C46, dim: 1}
  - {expr: R*a24 = a46*a68, dim: 2}
  - {expr: a68**2*C24**2 = a24**2*C24**2 + a57**2*S24**2, dim: 2}
  - {expr: R**2 + h**2 + a24**2 = a46**2 + a57**2 + a68**2, dim: 2}
  idle_if:
  - - {expr: S46*C24 = C46*S24, dim: 0}
  requires:
  - a24 > 0
  - S24 != 0
  - S46 != 0
  - sin(alpha46 - alpha24) != 0
  keys:
    a13: offset of link a24 on hinge 1 (moves the frame origin; any value)
    phi: azimuth of the S centre about hinge 1, degrees
    a24: Bennett link hinge 1 -> 2 (> 0)
    alpha24: Bennett twist hinge 1 -> 2, degrees (sin != 0)
    alpha46: Bennett twist hinge 2 -> 3, degrees (sin != 0, != alpha24)
    s: position of the S centre on the fourth Bennett axis from the foot of its common normal (a57 = s C24, a68
      = sqrt(a24^2 + s^2 S24^2), h = s C46; s = 0 is Waldron's hybrid)
    a57: alternative to s when cos(alpha24) != 0 (s = a57 / C24)
  defaults:
    a13: 0.3
    phi: 30.0
    a24: 1.0
    alpha24: 40.0
    alpha46: 65.0
    s: 0.8
  note: Eq. (26) is Waldron's hybrid with the S centre moved along the fourth Bennett axis. r3 = 0 is listed because
    it is not implied by the others at C24 = 0. Idle where sin(alpha46 - alpha24) = 0 (the folded Bennett linkage;
    the printed symmetric row).
