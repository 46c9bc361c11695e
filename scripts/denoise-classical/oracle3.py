# combined oracle-guided bilateral (both layers, guide = seed-1002 reference), vs seed 1001
from common import *
import oracle as O
ds = [load('s16_%d.exr' % s) for s in [1, 2]]
for sse, he, sss, hs, rmax in [(16, 0.1, 16, 0.3, 24), (24, 0.1, 24, 0.3, 36)]:
    O.RMAX = rmax
    outs = []
    for d in ds:
        b, e, s = layers(d)
        outs.append(O.oracle(e, O.GE, sse, he) + O.oracle(s, O.GS, sss, hs))
    print('oracle both layers E(ss%d,h%.1f) S(ss%d,h%.1f): RMSE %.5f' % (sse, he, sss, hs, np.sqrt(np.mean([rmse(o)**2 for o in outs]))), breakdown(outs[0]), flush=True)
