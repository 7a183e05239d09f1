# mobile.yaml with a46 rounded to two decimals and a68, xc, yc, zc moved off the family by 0.03 to 0.14
# (every other parameter as in mobile.yaml):
# `overcon check-rrrs examples/rigid.yaml` -> rigid, it closes only at two input angles.
name: eq26-rounded
a13: 0.3
a24: 1.0
a35: 0.0
a46: 1.41
a57: 0.6
a68: 1.16
alpha24: 40
alpha46: 65
xc: 1.42
yc: 0.82
zc: 0.77
