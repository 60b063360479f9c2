"""Two-sample statistics shared by the project's analysis scripts (authors-compare.py,
paper-claims.py): mean and standard error, Welch's t with its two-sided p value (Student t
with the Welch-Satterthwaite degrees of freedom, through the regularised incomplete beta
function), the paired t of matched samples, and Holm's family-wise correction. Plain Python: no numpy needed.

Welch's test is also in C++ (src/bench/stats.cpp, for `magrains bench`): these scripts read CSVs
offline and link nothing of the tool, and the tool cannot call Python, so both stay;
tests/unit/bench_stats_test.cpp (Stats.WelchEqualsTheScriptsTwoSampleWelch) holds them to the same
t and p, to 1e-12 relative.
"""
import math


def mean_se(xs):
    n = len(xs)
    m = sum(xs) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1)) if n > 1 else float("nan")
    return m, sd / math.sqrt(n), sd, n


def welch(a, b):
    """Welch's t and its two-sided p value (Student t with Welch-Satterthwaite dof)."""
    ma, sa, _, na = mean_se(a)
    mb, sb, _, nb = mean_se(b)
    se = math.hypot(sa, sb)
    if not se > 0:
        return 0.0 if ma == mb else float("inf"), 1.0 if ma == mb else 0.0
    t = (ma - mb) / se
    dof = se ** 4 / (sa ** 4 / (na - 1) + sb ** 4 / (nb - 1))
    return t, t_sf2(abs(t), dof)


def paired(a, b):
    """The paired t of two equally long samples (a_i with b_i: the same seed in two variants of
    one model) and its two-sided p: the mean difference over its standard error."""
    d = [x - y for x, y in zip(a, b)]
    m, se, _, n = mean_se(d)
    if not se > 0:
        return 0.0 if m == 0 else math.copysign(float("inf"), m), 1.0 if m == 0 else 0.0
    t = m / se
    return t, t_sf2(abs(t), n - 1)


def t_sf2(t, dof):
    """Two-sided tail of Student's t: the regularised incomplete beta I_{dof/(dof+t^2)}(dof/2, 1/2)."""
    x = dof / (dof + t * t)
    return betainc(dof / 2, 0.5, x)


def betainc(a, b, x):
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    lbeta = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log(1 - x)
    if x > (a + 1) / (a + b + 2):
        return 1 - betainc(b, a, 1 - x)
    # Lentz's continued fraction (Numerical Recipes' betacf).
    tiny, c, d = 1e-300, 1.0, 1 - (a + b) * x / (a + 1)
    d = 1 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        for num in (m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                    -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))):
            d = 1 + num * d
            d = 1 / (d if abs(d) > tiny else tiny)
            c = 1 + num / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
    return math.exp(lbeta) * h / a


def holm_min(ps):
    """Holm's step-down correction of the smallest of len(ps) p values (family-wise test)."""
    return min(1.0, len(ps) * min(ps)) if ps else 1.0
