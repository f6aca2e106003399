#!/usr/bin/env python3
"""Writes the flex example case files (RunSpec JSON) of the seed's cases S1-S4 and the section 2.3 spin-ups
(docs/reference/flexible-rig.md 4.2, 5.4). The rig is the same input as solvers/flex/seed_rig.cc. Run from this
directory: python3 generate.py"""
import json, math

RHO, E = 7833.0, 0.21e12
LUS, RT, LARM, LROD, TH, LH, DROP = 0.127, 0.254, 0.165, 0.29, 0.019, 0.104, 0.057

def box(m, dx, dy, dz):
    return dict(ixx=m*(dy*dy+dz*dz)/12, iyy=m*(dx*dx+dz*dz)/12, izz=m*(dx*dx+dy*dy)/12)

def v(x, y, z):
    return dict(x=x, y=y, z=z)

def rig(rigid_arm=False, elements=1, tank_mass=1.96):
    beams, bodies, joints = [], [], []
    a = 0.0127
    ms = RHO*math.pi*a*a*LUS
    bodies.append(dict(name="upper_shaft", mass=ms, centre=v(0, 0, LUS/2),
                       ixx=ms*(a*a/4+LUS*LUS/12), iyy=ms*(a*a/4+LUS*LUS/12), izz=ms*a*a/2))
    joints.append(dict(type="CLAMP", child="upper_shaft", parents=["hub"]))
    mc = RHO*0.0254*1.219*0.00635
    bodies.append(dict(name="cross_bar", mass=mc, centre=v(0, 0, LUS), **box(mc, 0.0254, 1.219, 0.00635)))
    joints.append(dict(type="CLAMP", child="cross_bar", parents=["hub"]))
    aw, ah = 0.0254, 0.0127
    for side in (1, 2):
        sg = 1.0 if side == 1 else -1.0
        s = str(side)
        if rigid_arm:
            ma = RHO*aw*ah*LARM
            bodies.append(dict(name="arm"+s, mass=ma, centre=v(sg*(RT-LARM/2), 0, LUS), **box(ma, LARM, aw, ah)))
        else:
            beams.append(dict(name="arm"+s, root=v(sg*(RT-LARM), 0, LUS), axis=v(sg, 0, 0), y_axis=v(0, sg, 0),
                              length=LARM, elements=elements,
                              section=dict(area=aw*ah, iyy=aw*ah**3/12, izz=ah*aw**3/12)))
        joints.append(dict(type="CLAMP", child="arm"+s, parents=["hub"]))
        mh = RHO*TH*TH*LH
        bodies.append(dict(name="head"+s, mass=mh, centre=v(sg*RT, 0, LUS), **box(mh, TH, LH, TH)))
        joints.append(dict(type="CLAMP", child="head"+s, parents=["arm"+s]))
        for tag, y in (("a", 0.0425), ("b", -0.0425)):
            beams.append(dict(name="rod"+s+tag, root=v(sg*RT, sg*y, LUS-TH/2), axis=v(0, 0, -1), y_axis=v(0, sg, 0),
                              length=LROD, elements=elements, section=dict(diameter=0.005)))
            joints.append(dict(type="CLAMP", child="rod"+s+tag, parents=["head"+s]))
        bodies.append(dict(name="tank"+s, mass=tank_mass, centre=v(sg*RT, 0, LUS-TH/2-LROD-DROP),
                           **box(tank_mass, 0.165, 0.165, 0.114)))
        joints.append(dict(type="TWO_BEAM_MOUNT", child="tank"+s, parents=["rod"+s+"a", "rod"+s+"b"]))
    # gravity: the seed's rounded 9.81 m/s^2 (the API's default is standard gravity 9.80665)
    return dict(beams=beams, bodies=bodies, joints=joints, lower_shaft_inertia=3.0e-4, gravity=9.81)

def write(name, title, spec):
    with open(name + ".json", "w") as f:
        json.dump({"title": title, "flex": spec}, f, indent=1)
        f.write("\n")

two_pi = 2*math.pi
for sid, ts, tilt, imp, nm, title in [
        ("s1_spinup_no_tilt", 3.0, 0.0, None, (0.25, 0.5), "S1: 0-60 rpm in 3 s, no tilt, gravity, 19 DOF"),
        ("s2_spinup_tilt_1deg", 3.0, math.radians(1.0), None, (0.25, 0.5), "S2: 0-60 rpm in 3 s, 1 deg initial tilt"),
        ("s3_impulse_1p5s", 1.0, 0.0, 1.5, (0.25, 0.5), "S3: 0-60 rpm in 1 s, 1 N s upward impulse on tank 1 at 1.5 s"),
        ("s4_impulse_1p3s_gamma06", 1.0, 0.0, 1.3, (0.3025, 0.6), "S4: as S3 at 1.3 s, (gamma, beta) = (0.6, 0.3025)")]:
    spec = rig()
    spec.update(spin=dict(kind="COSINE_RAMP", rate=two_pi, ramp_time=ts), initial_lambda1=tilt,
                integrator=dict(scheme="STAGGERED_DIRECT", beta=nm[0], gamma=nm[1], dt=0.005),
                end_time=10.0, output_interval=0.01)
    if imp is not None:
        spec["impulses"] = [dict(body="tank1", impulse=v(0, 0, 1.0), time=imp)]
    write(sid, title, spec)

# Section 2.3 spin-ups: collar, rigid arm, dry tank + frozen half-full glycerine (spec 5.4, 5.5 a).
for rpm in (30, 60):
    spec = rig(rigid_arm=True, elements=2, tank_mass=0.792)
    spec["tanks"] = [dict(body="tank"+s, liquid=dict(model="FROZEN", mass=1.1676, centre=v(0, 0, -0.02858),
                                                     inertia=2.712e-3)) for s in ("1", "2")]
    spec.update(collar=True, spin=dict(kind="COSINE_RAMP", rate=two_pi*rpm/60, ramp_time=1.0),
                integrator=dict(scheme="STAGGERED_DIRECT", dt=0.001), end_time=3.0, output_interval=0.01)
    write("spinup_%drpm" % rpm, "Section 2.3 spin-up to %d rpm, collar, rigid arm, frozen liquid" % rpm, spec)

spec = rig(rigid_arm=True, elements=4, tank_mass=0.792)
spec["tanks"] = [dict(body="tank"+s, liquid=dict(model="FROZEN", mass=1.1676, centre=v(0, 0, -0.02858),
                                                 inertia=2.712e-3)) for s in ("1", "2")]
spec.update(analysis="MODAL", collar=True, modal=dict(spin_rate=two_pi, modes=12))
write("modal_60rpm", "Modes of the collar rig at a steady 60 rpm (rigid arm, frozen liquid)", spec)

# Section 2.3 spin-up to 60 rpm coupled with the sloshing solver (spec 5.4, acceptance P4; docs/flex.md):
# the seed's mass-property coupling, a coarse 6 cells per radius grid so that the example runs in seconds.
spec = rig(rigid_arm=True, elements=2, tank_mass=0.792)
spec["tanks"] = [dict(body="tank"+s, liquid=dict(model="SLOSH", slosh=dict(
    cells_per_radius=6, fill_fraction=0.5, density=1260, viscosity=1260*6.5e-4, tank_radius=0.0762,
    coupling="MASS_PROPERTIES"))) for s in ("1", "2")]
spec.update(collar=True, spin=dict(kind="COSINE_RAMP", rate=two_pi, ramp_time=1.0),
            integrator=dict(scheme="STAGGERED_DIRECT", dt=0.001), end_time=3.0, output_interval=0.01)
write("coupled_spinup_60rpm", "Section 2.3 spin-up to 60 rpm, collar, rigid arm, liquid by the sloshing solver", spec)
