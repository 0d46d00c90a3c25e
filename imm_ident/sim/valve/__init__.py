"""Simulator of the valve-controlled machine (see .machine); split into modules next."""

from imm_ident.sim.valve.machine import *  # noqa: F401,F403
