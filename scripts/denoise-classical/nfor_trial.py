# NFOR-style (Bitterli et al. 2016) collaborative first-order regression with cross-buffer NL-means weights
import sys, time, itertools
from common import *
from filt import *
from nlm_trial import lay, pairs, REFE, REFS
def nlm_w(g, v, gq_fn, f, k, alpha=1.0):
    """returns w_fn(dy,dx): NL-means weight of p+d for p, from guide g (H,W,1), var v (H,W,1)"""
    def w_fn(dy, dx):
        gq = shift(g, dy, dx); vq = shift(v, dy, dx)
        d = ((g - gq)**2 - alpha*(v + np.minimum(v, vq))) / (1e-10 + k*k*(v + vq))
        d = boxrect(d.mean(-1), f, f)
        w = np.exp(-np.maximum(d, 0)); w[~np.isfinite(w)] = 0
        return w
    return w_fn
FEATSETS = {
  'none': [],
  'geom': ['nrm', 'dep', 'snrm', 'sdep'],
  'all': ['alb', 'nrm', 'dep', 'salb', 'snrm', 'sdep'],
  'surf': ['salb', 'snrm', 'sdep'],
}
def featmat(d1, d2, names, prefilter):
    F1, F2 = feats(d1), feats(d2)
    cols = []
    for n in names:
        a = (F1[n] + F2[n]) / 2
        if prefilter:
            v = ((F1[n] - F2[n])**2).mean(-1, keepdims=True) / 4
            v = box(v[..., 0], 1)[..., None]
            a = nlmeans(a, np.repeat(v, a.shape[-1], -1), r=5, f=1, k=1.0)
        s = a.reshape(-1, a.shape[-1]).std(0) + 1e-6
        cols.append(a / s)
    if not cols: return np.zeros(d1['R'].shape + (0,))
    return np.concatenate(cols, -1)
def run(d1, d2, which, fs, r=7, f=3, k=0.5, lam=1e-2, prefilter=True, vpre=1, F=None):
    u1, v1 = lay(d1, which); u2, v2 = lay(d2, which)
    g1 = (u1 @ LUM)[..., None]; g2 = (u2 @ LUM)[..., None]
    v1 = box(v1, vpre)[..., None]; v2 = box(v2, vpre)[..., None]
    if F is None: F = featmat(d1, d2, FEATSETS[fs], prefilter)
    a = regression(u1, F, nlm_w(g2, v2, None, f, k), r=r, lam=lam)
    b = regression(u2, F, nlm_w(g1, v1, None, f, k), r=r, lam=lam)
    return (a + b) / 2
if __name__ == '__main__':
    refl = {'beauty': REFRGB, 'emission': REFE, 'scattered': REFS}
    grid = list(itertools.product(['emission', 'scattered'], ['geom', 'all'], [5, 7], [1, 3], [0.5, 1.0], [1e-2]))
    if len(sys.argv) > 2: grid = [g for g in grid if g[0] == sys.argv[2]]
    for which, fs, r, f, k, lam in grid:
        t = time.time()
        outs = [run(a, b, which, fs, r, f, k, lam) for a, b in pairs]
        e = np.sqrt(np.mean([rmse(o, refl[which])**2 for o in outs]))
        print('%-9s %-5s r=%d f=%d k=%.1f lam=%g RMSE %.5f (%.1fs)' % (which, fs, r, f, k, lam, e, time.time()-t), flush=True)
