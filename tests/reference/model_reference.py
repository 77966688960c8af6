"""An independent reading of docs/model.md §2-5 in plain Python (cmath,
no numpy), written from docs/model.md rather than from the C++ code, used to check
`isac eval` on random cases."""
import cmath
import math

DEFAULTS = {
    "horizon": 50.0, "slots": 50, "alpha0_db": -70.0, "noise_dbm": -110.0,
    "los_c": 11.95, "los_d": 0.136, "kappa": 1.0, "rcs_dbsm": -17.0,
    "energy_c0": 798.6, "energy_c1": 88.6, "energy_c2": 11.5, "rotor_tip_speed": 120.0,
    "fuselage_drag_ratio": 0.6, "rotor_solidity": 0.005, "air_density": 1.226,
    "rotor_disc_area": 0.503, "hover_velocity": 4.3,
}


def cplx(z):
    return complex(z[0], z[1])


def p_los(theta, c, d):
    deg = theta * 180.0 / math.pi
    return 1.0 / (1.0 + c * math.exp(-d * (deg - c)))


def steer(theta, m):
    return [cmath.exp(-1j * math.pi * i * math.sin(theta)) for i in range(m)]


def geometry(uav, pt):
    r = math.sqrt((uav[0] - pt[0]) ** 2 + (uav[1] - pt[1]) ** 2)
    h = uav[2]
    d = math.sqrt(r * r + h * h)
    return d, math.atan2(h, r)


def matvec(a, x):
    return [sum(a[i][j] * x[j] for j in range(len(x))) for i in range(len(a))]


def quad(h, cov):
    """h^H cov h"""
    y = matvec(cov, h)
    return sum(h[i].conjugate() * y[i] for i in range(len(h))).real


def evaluate(case):
    prm = dict(DEFAULTS)
    prm.update(case.get("params", {}))
    tau = prm["horizon"] / prm["slots"]
    alpha0 = 10 ** (prm["alpha0_db"] / 10)
    noise = 10 ** ((prm["noise_dbm"] - 30) / 10)
    rcs = 10 ** (prm["rcs_dbsm"] / 10)
    c, dd, kappa = prm["los_c"], prm["los_d"], prm["kappa"]
    uavs, users, targets = case["uavs"], case["users"], case["targets"]
    uu, tu = case["user_uav"], case["target_uav"]
    g = [[cplx(z) for z in v] for v in case["g"]]
    isens = [[[cplx(z) for z in row] for row in k] for k in case["isens"]]
    m = len(g[0]) if g else len(isens[0])

    def chan(u, v):
        d, th = geometry(uavs[u], users[v])
        p = p_los(th, c, dd)
        a = steer(th, m)
        nl = [cplx(z) for z in case["nlos_user"][u][v]]
        s = math.sqrt(alpha0 / (d * d))
        return [s * (math.sqrt(p) * a[i] + math.sqrt(1 - p) * nl[i]) for i in range(m)]

    sinr, rate = [], []
    for v in range(len(users)):
        sig, intf = 0.0, noise
        for w in range(len(users)):
            h = chan(uu[w], v)
            val = abs(sum(h[i].conjugate() * g[w][i] for i in range(m))) ** 2
            if w == v:
                sig = val
            else:
                intf += val
        for k in range(len(targets)):
            intf += quad(chan(tu[k], v), isens[k])
        sinr.append(sig / intf)
        rate.append(tau * math.log2(1 + sig / intf))

    crb = []
    for k in range(len(targets)):
        d, th = geometry(uavs[tu[k]], targets[k])
        p = p_los(th, c, dd)
        dp = p * (1 - p) * dd * 180.0 / math.pi
        a = steer(th, m)
        da = [-1j * math.pi * i * math.cos(th) * a[i] for i in range(m)]
        phi = [[cplx(z) for z in row] for row in case["nlos_echo"][k]]
        # derivative of sqrt(p) and sqrt(kappa (1 - p)) by the chain rule
        dsl = dp / (2 * math.sqrt(p))
        dsn = -kappa * dp / (2 * math.sqrt(kappa * (1 - p))) if p < 1 else 0.0
        adot = [[math.sqrt(p) * (da[i] * a[j].conjugate() + a[i] * da[j].conjugate())
                 + dsl * a[i] * a[j].conjugate() + dsn * phi[i][j]
                 for j in range(m)] for i in range(m)]
        # tr(A'^H A' I) = sum_ij (A'^H A')_ij I_ji
        q = [[sum(adot[r][i].conjugate() * adot[r][j] for r in range(m)) for j in range(m)]
             for i in range(m)]
        tr = sum(q[i][j] * isens[k][j][i] for i in range(m) for j in range(m)).real
        beta = rcs / (2 * d)
        crb.append(noise / (2 * beta * beta * tr) if tr > 0 else None)

    power = [0.0] * len(uavs)
    for v in range(len(users)):
        power[uu[v]] += sum(abs(z) ** 2 for z in g[v])
    for k in range(len(targets)):
        power[tu[k]] += sum(isens[k][i][i].real for i in range(m))

    out = {"sinr": sinr, "rate": rate, "crb": crb, "power": power}
    if "trajectory" in case:
        e = []
        for path in case["trajectory"]:
            tot = 0.0
            for n in range(1, len(path)):
                vh = math.hypot(path[n][0] - path[n - 1][0], path[n][1] - path[n - 1][1]) / tau
                ac = abs(path[n][2] - path[n - 1][2]) / tau
                a0 = prm["hover_velocity"]
                induced = math.sqrt(math.sqrt(1 + vh ** 4 / (4 * a0 ** 4)) - vh * vh / (2 * a0 * a0))
                tot += tau * (prm["energy_c0"] * (1 + 3 * vh * vh / prm["rotor_tip_speed"] ** 2)
                              + 0.5 * prm["fuselage_drag_ratio"] * prm["rotor_solidity"]
                              * prm["air_density"] * prm["rotor_disc_area"] * vh ** 3
                              + prm["energy_c1"] * induced + prm["energy_c2"] * ac)
            e.append(tot)
        out["energy_flight"] = e
    return out
