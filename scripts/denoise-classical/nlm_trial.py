# Dual-buffer NL-means (Rousselle et al. 2012) on beauty and on each light layer
import sys, time, itertools
from common import *
from filt import *
_, REFE, REFS = layers(REF)
NP = int(sys.argv[1]) if len(sys.argv) > 1 else 3
pairs = [(load('s8_%d.exr'%s), load('s8_%d.exr'%(s+1))) for s in range(101, 101+2*NP, 2)]
def lay(d, which):
    b, e, s = layers(d)
    if which == 'beauty': return b, d['variance']
    if which == 'emission': return e, d['emission.variance']
    return s, d['scattered.variance']
def run(d1, d2, which, r, f, k, vpre, dual=True):
    u1, v1 = lay(d1, which); u2, v2 = lay(d2, which)
    g1 = (u1 @ LUM)[..., None]; g2 = (u2 @ LUM)[..., None]
    v1 = box(v1, vpre)[..., None]; v2 = box(v2, vpre)[..., None]
    if dual:
        a = nlmeans(u1, v1, g2, v2, r=r, f=f, k=k); b = nlmeans(u2, v2, g1, v1, r=r, f=f, k=k)
        return (a + b) / 2
    u = (u1+u2)/2; g = (g1+g2)/2; v = (v1+v2)/4
    return nlmeans(u, v, g, v, r=r, f=f, k=k)
if __name__ == '__main__':
    refl = {'beauty': REFRGB, 'emission': REFE, 'scattered': REFS}
    res = {}
    for which in ['emission', 'scattered', 'beauty']:
        for r, f, k, vpre, dual in itertools.product([5, 10], [1, 3], [0.3, 0.6, 1.2], [1], [True]):
            t = time.time()
            outs = [run(a, b, which, r, f, k, vpre, dual) for a, b in pairs]
            e = np.sqrt(np.mean([rmse(o, refl[which])**2 for o in outs]))
            res[(which, r, f, k, vpre, dual)] = e
            print('%-9s r=%2d f=%d k=%.2f vpre=%d dual=%d  RMSE %.5f  (%.1fs)' % (which, r, f, k, vpre, dual, e, time.time()-t), flush=True)
    for which in ['emission', 'scattered', 'beauty']:
        best = min((v, kk) for kk, v in res.items() if kk[0] == which); print('BEST', which, best)
