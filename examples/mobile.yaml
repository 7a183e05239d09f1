# A member of the new asymmetric family (Eq. 26), written at full precision:
# `overcon check-rrrs examples/mobile.yaml` -> mobile, full turn, family new-asymmetric.
name: eq26-member
a13: 0.3
a24: 1.0
a35: 0.0
a46: 1.4099646187620487
a57: 0.6
a68: 1.1195855254401357
alpha24: 40
alpha46: 65
xc: 1.367086899227061
yc: 0.7892879892743543
zc: 0.6310133756887475
