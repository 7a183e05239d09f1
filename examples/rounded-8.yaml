# The same linkage as mobile.yaml with its lengths rounded to 8 decimals (1e-8 of the link scale):
# `overcon check-rrrs examples/rounded-8.yaml` -> rigid, closure gap 4.4e-9: a play of 4.4e-9 link
# lengths in the joints would let it run through the full turn that mobile.yaml makes.
name: eq26-8-decimals
a13: 0.3
a24: 1.0
a35: 0.0
a46: 1.40996462
a57: 0.6
a68: 1.11958553
alpha24: 40
alpha46: 65
xc: 1.3670869
yc: 0.78928799
zc: 0.63101338
