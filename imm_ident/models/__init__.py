"""Pure physics of both machines, SI throughout, one module per subsystem.

No I/O and no logging here. Each function cites its equation: "eq. (n)" is the paper
(seeds/001, the servo-pump machine), "6.n" is the thesis (seeds/000, the valve machine).
Pressures are absolute unless a name says gauge.
"""
