# Offline verification for numfmt.c (own derivation):
#  - integer approximations of floor(q log10 2), floor(log10(3/4 2^q)), floor(e log2 10)
#  - table g(k) = floor(10^-k * 2^(127 - floor(log2 10^-k))) + 1, 128-bit
#  - gap bound: for every q and every C <= 2^55+2, C*2^q*10^-k is an integer
#    or at distance >= 2^-64 from every integer, and C<<h < 2^64.
from fractions import Fraction as F
import math, sys

def flog10pow2_exact(q):   # floor(log10(2^q))
    x = F(2)**q; k = 0
    # find k with 10^k <= x < 10^(k+1)
    k = math.floor(q*math.log10(2))
    while F(10)**k > x: k -= 1
    while F(10)**(k+1) <= x: k += 1
    return k
def flog10_34pow2_exact(q):
    x = F(3,4)*F(2)**q
    k = math.floor(math.log10(3/4)+q*math.log10(2))
    while F(10)**k > x: k -= 1
    while F(10)**(k+1) <= x: k += 1
    return k
def flog2pow10_exact(e):   # floor(log2(10^e))
    x = F(10)**e
    j = math.floor(e*math.log2(10))
    while F(2)**j > x: j -= 1
    while F(2)**(j+1) <= x: j += 1
    return j

QMIN, QMAX = -1074, 971
kk = {q: flog10pow2_exact(q) for q in range(QMIN, QMAX+1)}
ki = {q: flog10_34pow2_exact(q) for q in range(QMIN+1, QMAX+1)}
# constants: floor(q*M >> S)
def ok(M, S, off, f, rng):
    return all(((q*M + off) >> S) == f(q) for q in rng)
assert ok(315653, 20, 0, lambda q: kk[q], range(QMIN, QMAX+1)), "log10 2"
offs = [o for o in range(-140000, -120000) if ok(315653, 20, o, lambda q: ki[q], range(QMIN+1, QMAX+1))]
print("offsets for 3/4:", offs[0], offs[-1], len(offs))
emin = -max(kk.values()) - 1; emax = -min(min(kk.values()), min(ki.values()))
l2 = {e: flog2pow10_exact(e) for e in range(emin-2, emax+3)}
assert ok(1741647, 19, 0, lambda e: l2[e], range(emin-2, emax+3)), "log2 10"
print("e range", emin, emax)

KMIN = min(min(kk.values()), min(ki.values())); KMAX = max(kk.values())
print("k range", KMIN, KMAX)
def g(k):
    e = l2[-k]
    m = F(10)**(-k) * F(2)**(127 - e)
    gv = math.floor(m) + 1
    assert 2**127 <= gv < 2**128
    return gv

def h_of(q, k):
    return q + l2[-k] + 1

def min_dist(alpha, N):
    # min over 1<=C<=N of ||C alpha|| excluding exact integers (alpha rational in [0,1))
    a, b = alpha.numerator, alpha.denominator
    if b <= N:
        return F(1, b)  # residues are multiples of 1/b
    # continued fraction convergents of a/b; largest q_n <= N < q_{n+1}
    p0, q0, p1, q1 = 0, 1, 1, 0  # p_{-2},q_{-2},p_{-1},q_{-1}
    x = alpha
    best = None
    while True:
        ai = math.floor(x)
        p2, q2 = ai*p1 + p0, ai*q1 + q0
        if q2 > N:
            break
        p0, q0, p1, q1 = p1, q1, p2, q2
        frac = x - ai
        if frac == 0: break
        x = 1/frac
    # q1 <= N < q2 ; best approximation: ||C alpha|| >= ||q1 alpha|| for C < q2
    return abs(q1*alpha - p1)

N = 2**55 + 2
worst = F(1)
maxh = 0
for q in range(QMIN, QMAX+1):
    k = kk[q]
    beta = F(2)**q / F(10)**k
    d = min_dist(beta - math.floor(beta), N)
    worst = min(worst, d)
    h = h_of(q, k)
    maxh = max(maxh, h)
    assert h >= 0 and (N << h) < 2**64, (q, h)
    # error of approximation: x*(g - m)/2^128 < 2^-64 automatically since x<2^64
print("regular: worst gap 2^%.2f, max h %d" % (math.log2(worst), maxh))
worsti = F(1)
for q in range(QMIN+1, QMAX+1):
    k = ki[q]
    beta = F(2)**q / F(10)**k
    h = h_of(q, k)
    for C in (2**54 - 1, 2**54, 2**54 + 2):
        assert (C << h) < 2**64
        w = C*beta
        fr = w - math.floor(w)
        if fr: worsti = min(worsti, fr, 1-fr)
print("irregular: worst gap 2^%.2f" % math.log2(worsti))
assert worst > F(1, 2**66) and worsti > F(1, 2**66)
assert (N << maxh) < 2**62
print('exactness threshold 2^-66 verified')

if len(sys.argv) > 1:
    with open(sys.argv[1], "w") as f:
        f.write("")
        ks = list(range(KMIN, KMAX+1))
        for i in range(0, len(ks), 2):
            parts = []
            for k in ks[i:i+2]:
                gv = g(k)
                parts.append("{0x%016x, 0x%016x}" % (gv >> 64, gv & (2**64-1)))
            f.write("    " + ", ".join(parts) + ",\n")
