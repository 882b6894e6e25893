import eompc, numpy as np, csv, math, sys
tr=eompc.Trajectory.preset()
ts=np.arange(0,tr.duration,0.01)
S=np.asarray(tr.sample(ts))
P=S[:,:3]; Y=S[:,5]
rows=list(csv.DictReader(open(sys.argv[1])))
last=0; out=[]
for r in rows:
    p=np.array([float(r['x']),float(r['y']),float(r['z'])])
    lo=max(0,last-400); hi=min(len(P),last+400)
    d=np.linalg.norm(P[lo:hi]-p,axis=1); i=lo+int(np.argmin(d)); last=max(last,i)
    e=(float(r['yaw'])-Y[last]+math.pi)%(2*math.pi)-math.pi
    sig = float(r['s']) if 's' in r else None
    out.append((abs(math.degrees(e)),float(r['t']),ts[last],d.min(),sig))
print("max heading err at projection %.1f deg; >10deg: %d of %d"%(max(o[0] for o in out), sum(o[0]>10 for o in out), len(out)))
for o in sorted(out,reverse=True)[:5]: print(o)
