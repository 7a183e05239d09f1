# The same linkage as mobile.yaml with its parameters rounded to two decimals:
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
