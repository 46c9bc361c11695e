# Method 3: per-layer joint (cross) bilateral filter with strong feature weights, class gate,
# optional variance-normalised colour weight; emission guided by first-hit features (not demodulated),
# scattered light guided by and demodulated with the surface-behind-the-glow features.
import sys, time, itertools
from common import *
from filt import *
_, REFE, REFS = layers(REF)
def classmap(F, pre):
    a = F['alb' if pre=='' else 'salb']; hit = F['hit' if pre=='' else 'shit'] > 0
    c = np.full(hit.shape, 2.0); c[~hit] = 0; c[hit & (a.max(-1) == 0)] = 1
    if pre == '': c[hit & (a.max(-1) > 0) & (a.max(-1) < 1e9)] = 2
    return c
def bilateral(u, v, F, which, ss, sn, sz, sa, k, r=None, keep_zero_var=True, guide=None, gv=None):
    """u (H,W,3), v (H,W) variance of the mean of luminance (or None), F feature dict"""
    pre = '' if which == 'emission' else 's'
    n = F[pre+'nrm' if pre else 'nrm']; z = F[pre+'dep' if pre else 'dep'][..., 0]; a = F[pre+'alb' if pre else 'alb']
    cls = classmap(F, pre)
    if which == 'scattered':   # demodulate
        dem = np.where(a > 1e-3, a, 1.0); u = u / dem
        if v is not None: v = v / np.maximum((dem @ LUM)**2, 1e-6)
    if guide is None: guide, gv = u, v
    g = guide @ LUM
    if gv is not None: gvb = box(gv, 1)
    r = r if r is not None else int(min(15, np.ceil(2*ss)))
    num = np.zeros_like(u); den = np.zeros(u.shape[:2])
    for dy in range(-r, r+1):
        for dx in range(-r, r+1):
            w = np.exp(-(dx*dx+dy*dy)/(2*ss*ss)) * np.ones(u.shape[:2])
            w = w * np.exp(-((n - shift(n, dy, dx))**2).sum(-1) / (sn*sn))
            zq = shift(z, dy, dx); w = w * np.exp(-((z - zq) / np.maximum(z, 1e-3))**2 / (sz*sz))
            w = w * np.exp(-((a - shift(a, dy, dx))**2).sum(-1) / (sa*sa))
            w = w * (shift(cls, dy, dx, -1) == cls)
            if k is not None and gv is not None:
                vq = shift(gvb, dy, dx)
                dd = ((g - shift(g, dy, dx))**2 - (gvb + np.minimum(gvb, vq))) / (k*k*(gvb + vq) + 1e-12)
                w = w * np.exp(-np.maximum(dd, 0))
            uq = shift(u, dy, dx); ok = np.isfinite(uq).all(-1) & np.isfinite(w); w = np.where(ok, w, 0)
            num += w[..., None] * np.where(ok[..., None], uq, 0); den += w
    out = num / np.maximum(den, 1e-30)[..., None]
    if keep_zero_var and v is not None: out[v <= 0] = u[v <= 0]
    if which == 'scattered': out = out * dem
    return out
def run16(d, which, **kw):
    b, e, s = layers(d); F = feats(d)
    u, v = (e, F['evar']) if which == 'emission' else (s, F['svar'])
    return bilateral(u, v, F, which, **kw)
if __name__ == '__main__':
    seeds = [1, 2, 3]
    ds = [load('s16_%d.exr' % s) for s in seeds]
    refl = {'emission': REFE, 'scattered': REFS}
    which = sys.argv[1]
    for ss, sn, k, sa in itertools.product([1.5, 3, 6], [0.1, 0.3], [None, 1.0, 3.0], [0.05]):
        t = time.time()
        outs = [run16(d, which, ss=ss, sn=sn, sz=0.02, sa=sa, k=k) for d in ds]
        e = np.sqrt(np.mean([rmse(o, refl[which])**2 for o in outs]))
        print('%-9s ss=%.1f sn=%.2f k=%s sa=%.2f RMSE %.5f | %s (%.1fs)' % (which, ss, sn, k, sa, e, breakdown(outs[0], refl[which]), time.time()-t), flush=True)
