"""Independent reference for the NMPC of MODEL.md §7.2: the same optimal control problem solved by
CasADi + IPOPT in a closed loop with the thesis' Euler model as the plant (RK4, 1 ms sub-steps),
the ch3-nominal helix from the thesis' initial state.

    python tools/nmpc_ipopt.py [SECONDS]      (needs: pip install -r tools/requirements-reference.txt)

Prints prmse_cm, armse_deg and the per-step IPOPT solve times; `quadsim bench-mpc --python PY`
runs it and compares with our Clarabel SQP/RTI on the same plant. The problem matches
fmu-controllers/src/nmpc: N = 20, h = 0.01, Q, H = 10 Q, R = 1e-4 I, the wrench box, references
from the trajectory with the angle references of MODEL.md §7.1 (tilt clamp 45 deg, v3 >= 0.1 g), the
roll/pitch rate references as differences of successive stage references. The soft state set
(|phi|, |theta| <= 80 deg) is left out: it is inactive on this run.
"""
import math
import sys
import time

import casadi as ca
import numpy as np

M, G = 0.486, 9.806
J = np.array([3.8278e-3, 3.8288e-3, 7.6566e-3])
K = np.array([5.567e-4, 5.567e-4, 6.354e-4])
H_STEP, N = 0.01, 20
Q = np.diag([150, 150, 100, 19, 19, 10, 1, 2, 2, 2, 0.2, 0.2])
QN = 10 * Q
R = 1e-4 * np.eye(4)
U_MIN = np.array([0.0, -0.5849, -0.5849, -0.0507])
U_MAX = np.array([9.3585, 0.5849, 0.5849, 0.0507])
TILT_MAX, V3_MIN = 0.7853981633974483, 0.9806


def f(x, u, lib):
    sf, cf = lib.sin(x[6]), lib.cos(x[6])
    st, ct = lib.sin(x[7]), lib.cos(x[7])
    sp, cp = lib.sin(x[8]), lib.cos(x[8])
    t = u[0]
    return [
        x[3], x[4], x[5],
        (cf * st * cp + sf * sp) * t / M - K[0] * x[3] / M,
        (cf * st * sp - sf * cp) * t / M - K[1] * x[4] / M,
        cf * ct * t / M - G - K[2] * x[5] / M,
        x[9], x[10], x[11],
        (J[1] - J[2]) / J[0] * x[10] * x[11] + u[1] / J[0],
        (J[2] - J[0]) / J[1] * x[9] * x[11] + u[2] / J[1],
        (J[0] - J[1]) / J[2] * x[9] * x[10] + u[3] / J[2],
    ]


def rk4(x, u, h, lib, vec):
    k1 = vec(f(x, u, lib))
    k2 = vec(f(x + h / 2 * k1, u, lib))
    k3 = vec(f(x + h / 2 * k2, u, lib))
    k4 = vec(f(x + h * k3, u, lib))
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def helix(t):
    pos = np.array([0.5 * math.cos(t / 2), 0.5 * math.sin(t / 2), 0.1 * t])
    vel = np.array([-0.25 * math.sin(t / 2), 0.25 * math.cos(t / 2), 0.1])
    acc = np.array([-0.125 * math.cos(t / 2), -0.125 * math.sin(t / 2), 0.0])
    return pos, vel, acc, math.pi / 3


def wrap(a):
    w = (a + math.pi) % (2 * math.pi) - math.pi
    return w + 2 * math.pi if w <= -math.pi else w


def thrust_attitude(v, psi):
    v3 = max(v[2], V3_MIN)
    hor = math.hypot(v[0], v[1])
    max_h = v3 * math.tan(TILT_MAX)
    k = max_h / hor if hor > max_h else 1.0
    v1, v2 = v[0] * k, v[1] * k
    s, c = math.sin(psi), math.cos(psi)
    a, b = v1 * c + v2 * s, v1 * s - v2 * c
    return M * math.sqrt(v1 * v1 + v2 * v2 + v3 * v3), math.atan2(b, math.hypot(a, v3)), math.atan2(a, v3)


def references(t, x0):
    ys, us = [], []
    for j in range(N + 1):
        pos, vel, acc, psi = helix(t + j * H_STEP)
        v = acc + np.array([0, 0, G]) + K * vel / M
        thrust, phi_d, theta_d = thrust_attitude(v, psi)
        y = np.zeros(12)
        y[0:3], y[3:6] = pos, vel
        y[6], y[7] = phi_d, theta_d
        y[8] = x0[8] + wrap(psi - x0[8])
        ys.append(y)
        us.append(np.array([thrust, 0, 0, 0]))
    for j in range(N + 1):
        a, b = (j, j + 1) if j < N else (j - 1, j)
        ys[j][9] = (ys[b][6] - ys[a][6]) / H_STEP
        ys[j][10] = (ys[b][7] - ys[a][7]) / H_STEP
    return ys, us[:N]


def build_solver():
    opti = ca.Opti()
    X = opti.variable(12, N + 1)
    U = opti.variable(4, N)
    X0 = opti.parameter(12)
    Y = opti.parameter(12, N + 1)
    UR = opti.parameter(4, N)
    cost = 0
    for j in range(N):
        e = X[:, j] - Y[:, j]
        du = U[:, j] - UR[:, j]
        cost += ca.mtimes([e.T, Q, e]) + ca.mtimes([du.T, R, du])
        opti.subject_to(X[:, j + 1] == rk4(X[:, j], U[:, j], H_STEP, ca, lambda l: ca.vertcat(*l)))
        opti.subject_to(opti.bounded(U_MIN, U[:, j], U_MAX))
    e = X[:, N] - Y[:, N]
    cost += ca.mtimes([e.T, QN, e])
    opti.subject_to(X[:, 0] == X0)
    opti.minimize(cost)
    opti.solver("ipopt", {"print_time": False, "expand": True}, {"print_level": 0, "tol": 1e-8, "sb": "yes"})
    return opti, X, U, X0, Y, UR


def main(seconds):
    opti, X, U, X0, Y, UR = build_solver()
    d = math.pi / 180
    x = np.array([0, 1, 1, 0, 0, 0.1, -10 * d, 35 * d, 30 * d, 0, 0, 0], dtype=float)
    steps = round(seconds / H_STEP)
    x_guess, u_guess = None, None
    pos_err, att_err, times = [], [], []
    for k in range(steps + 1):
        t = k * H_STEP
        ys, us = references(t, x)
        opti.set_value(X0, x)
        opti.set_value(Y, np.array(ys).T)
        opti.set_value(UR, np.array(us).T)
        if x_guess is not None:
            opti.set_initial(X, x_guess)
            opti.set_initial(U, u_guess)
        else:
            opti.set_initial(X, np.tile(x, (N + 1, 1)).T)
            opti.set_initial(U, np.array(us).T)
        t0 = time.perf_counter()
        sol = opti.solve()
        times.append(time.perf_counter() - t0)
        xs, uopt = sol.value(X), sol.value(U)
        u = np.clip(uopt[:, 0], U_MIN, U_MAX)
        pos, _, _, _ = helix(t)
        pos_err.append(float(np.sum((pos - x[0:3]) ** 2)))
        att_err.append(sum(wrap(ys[0][6 + i] - x[6 + i]) ** 2 for i in range(3)))
        # shift the plan (warm start)
        x_guess = np.hstack([xs[:, 1:], xs[:, -1:]])
        u_guess = np.hstack([uopt[:, 1:], uopt[:, -1:]])
        if k == steps:
            break
        for _ in range(10):
            x = np.array(rk4(x, u, H_STEP / 10, np, np.array)).astype(float)
    times.sort()
    prmse = 100 * math.sqrt(sum(pos_err) / len(pos_err))
    armse = math.degrees(math.sqrt(sum(att_err) / len(att_err)))
    print(f"prmse_cm {prmse:.6f}")
    print(f"armse_deg {armse:.6f}")
    print(f"median_ms {1e3 * times[len(times) // 2]:.4f}")
    print(f"p99_ms {1e3 * times[int(0.99 * (len(times) - 1))]:.4f}")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 10.0)
