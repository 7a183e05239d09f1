# Table 2: overconstrained RRRS linkages (Section 3, Fig. 2).
# `published` is the Table 2 row as printed (a special placement); `derived` are the family's
# conditions reduced from Eq. (25) (A = B = C = D = E = 0), re-derived by the project.
# Each condition is "lhs = rhs" with its length dimension `dim` (the residual is divided by
# scale**dim). Names: a13 a24 a35 a46 a57 a68, zc, h = zc - a13, R = sqrt(xc^2 + yc^2),
# S24 C24 S46 C46 (sine and cosine of alpha24, alpha46).
kind: rrrs_families
entries:
  - id: bennett-spherical
    name: "Bennett's spherical hybrid"
    notation: "($$$)-($$$)"
    source: Table 2 (row 1); Eq. (25) with a46 = 0
    published:
      - {expr: "a24 = 0", dim: 1}
      - {expr: "a46 = 0", dim: 1}
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a13 = 0", dim: 1}
      - {expr: "zc = a57", dim: 1}
      - {expr: "R = a68", dim: 1}
    derived:
      - {expr: "a24 = 0", dim: 1}
      - {expr: "a46 = 0", dim: 1}
      - {expr: "a35 = 0", dim: 1}
      - {expr: "R**2 + h**2 = a57**2 + a68**2", dim: 2}
    note: >-
      All three hinge axes meet in one point; the S centre keeps a constant distance from it.
      The printed a13 = 0, z = a57, R = a68 is one placement of R^2 + h^2 = a57^2 + a68^2.
  - id: bennett-plano-spherical
    name: "Bennett's plano-spherical hybrid"
    notation: "($$$)-[$$$]"
    source: Table 2 (row 2); Eq. (25) with S46 = 0
    published:
      - {expr: "S24 = 0", dim: 0}
      - {expr: "S46 = 0", dim: 0}
      - {expr: "zc - a13 - a57 - a35 = 0", dim: 1}
    derived:
      - {expr: "S24 = 0", dim: 0}
      - {expr: "S46 = 0", dim: 0}
      - {expr: "h = C24*(a35 + a57*C46)", dim: 1}
    note: >-
      Three parallel hinges (a planar four-bar) with the S centre in the plane of motion; the
      printed row takes alpha24 = alpha46 = 0, the derived form admits anti-parallel hinges too.
  - id: harrisberger-sphero-orthogonal
    name: "Harrisberger's sphero-orthogonal hybrid"
    notation: "($$$)-<$$$$>"
    source: Table 2 (row 3); Eq. (25) with C24 = C46 = 0
    published:
      - {expr: "C24 = 0", dim: 0}
      - {expr: "C46 = 0", dim: 0}
      - {expr: "a13 = 0", dim: 1}
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a46 = a24", dim: 1}
      - {expr: "R = a68", dim: 1}
      - {expr: "zc = a57", dim: 1}
    derived:
      - {expr: "C24 = 0", dim: 0}
      - {expr: "C46 = 0", dim: 0}
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a46 = a24", dim: 1}
      - {expr: "R = a68", dim: 1}
      - {expr: "h**2 = a57**2", dim: 2}
    note: The printed a13 = 0, z = a57 is one placement of h = +-a57.
  - id: waldron-spherical-bennett
    name: "Waldron's spherical-Bennett hybrid"
    notation: "($$$)-{$$$}"
    source: Table 2 (row 4); Eq. (25) with a35 = a57 = 0
    published:
      - {expr: "a13 = 0", dim: 1}
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a57 = 0", dim: 1}
      - {expr: "zc = 0", dim: 1}
      - {expr: "R*a24 = a46*a68", dim: 2}
      - {expr: "a46**2*S24**2 = a24**2*S46**2", dim: 2}
    derived:
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a57 = 0", dim: 1}
      - {expr: "h = 0", dim: 1}
      - {expr: "a46**2*S24**2 = a24**2*S46**2", dim: 2}
      - {expr: "R*a24 = a46*a68", dim: 2}
      - {expr: "R**2 + h**2 + a24**2 = a46**2 + a57**2 + a68**2", dim: 2}
    note: >-
      The printed row omits the condition C = 0 of Eq. (25) (r3 = 0), which here reads
      (a46 - a24)(a68 - a24) = 0; without it the linkage does not move.
  - id: new-symmetric
    name: New symmetric RRRS linkage
    notation: "($$$)-{$$$}"
    source: Table 2 (row 5); Eq. (25) with a35 = 0, S46^2 = S24^2
    published:
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a46 = a24", dim: 1}
      - {expr: "zc = a57 + a13", dim: 1}
      - {expr: "R*a24 = a46*a68", dim: 2}
      - {expr: "a68**2*C24**2 = a24**2*C24**2 + a57**2*S24**2", dim: 2}
    derived:
      - {expr: "a35 = 0", dim: 1}
      - {expr: "S46**2 = S24**2", dim: 0}
      - {expr: "a46 = a24", dim: 1}
      - {expr: "h*C24 = a57*C46", dim: 1}
      - {expr: "R = a68", dim: 1}
      - {expr: "R**2 + h**2 + a24**2 = a46**2 + a57**2 + a68**2", dim: 2}
    note: >-
      The printed row omits alpha46 = alpha24 (A = 0 with a46 = a24 forces S46^2 = S24^2) and
      over-specifies a68 (the Eq. 26 value is not needed when the twists are equal).
  - id: new-asymmetric
    name: New asymmetric RRRS linkage
    notation: "($$$)-{$$$}"
    source: Table 2 (row 6); Eq. (26)
    published:
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a46*S24 = a24*S46", dim: 1}
      - {expr: "h*C24 = a57*C46", dim: 1}
      - {expr: "R*a24 = a46*a68", dim: 2}
      - {expr: "a68**2*C24**2 = a24**2*C24**2 + a57**2*S24**2", dim: 2}
    derived:
      - {expr: "a35 = 0", dim: 1}
      - {expr: "a46**2*S24**2 = a24**2*S46**2", dim: 2}
      - {expr: "h*C24 = a57*C46", dim: 1}
      - {expr: "R*a24 = a46*a68", dim: 2}
      - {expr: "a68**2*C24**2 = a24**2*C24**2 + a57**2*S24**2", dim: 2}
    note: Eq. (26); a68^2 = a24^2 + a57^2 tan^2(alpha24) is written multiplied by C24^2.
