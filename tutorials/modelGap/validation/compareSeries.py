#!/usr/bin/env python3
# RMS differences of the strain columns between successive tables of
# build/cmake/src/modelGap/modelGapShellConvergence (each resampled on the first one's times).
import sys, math, bisect
def load(f):
    rows=[list(map(float,l.split())) for l in open(f) if not l.startswith('#')]
    return rows
def interp(x, t, y):
    i = bisect.bisect_left(t, x)
    if i<=0: return y[0]
    if i>=len(t): return y[-1]
    w=(x-t[i-1])/(t[i]-t[i-1]); return y[i-1]*(1-w)+y[i]*w
files = sys.argv[1:]
D = [load(f) for f in files]
print("file                          max    @0.035 @0.05  @0.08  @0.12  @0.14  @0.22")
for f,d in zip(files,D):
    t=[r[0] for r in d]; s=[r[1] for r in d]
    print(f"{f:28s} "+" ".join(f"{v:.4f}" for v in [max(s)]+[interp(x,t,s) for x in (0.035,0.05,0.08,0.12,0.14,0.22)]))
def rms(a,b,k):
    tb=[r[0] for r in b]; yb=[r[k] for r in b]
    return math.sqrt(sum((interp(r[0],tb,yb)-r[k])**2 for r in a)/len(a))
for i in range(len(D)-1):
    a,b=D[i],D[i+1]
    seg=math.sqrt(sum(rms(a,b,k)**2 for k in range(2,12))/10)
    print(f"RMS {files[i]} vs {files[i+1]}: strain {rms(a,b,1):.4f} segments {seg:.4f}")
