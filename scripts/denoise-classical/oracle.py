# Oracle bound: a cross-bilateral filter of the 16-spp layer guided by the *second reference* (seed 1002,
# noise-free up to 0.0016), evaluated against seed 1001. No classical guide can be better than the truth itself.
import sys, itertools
from common import *
from filt import *
_, REFE, REFS = layers(REF)
_, GE, GS = layers(REF2)
RMAX = 12
def oracle(u, guide, ss, h, rel=True):
    r = int(min(RMAX, np.ceil(2*ss))); g = guide @ LUM
    num = np.zeros_like(u); den = np.zeros(u.shape[:2])
    for dy in range(-r, r+1):
        for dx in range(-r, r+1):
            gq = shift(g, dy, dx)
            sc = (h * np.maximum(np.abs(g), 1e-3))**2 if rel else h*h
            w = np.exp(-(dx*dx+dy*dy)/(2*ss*ss)) * np.exp(-(g-gq)**2/sc) * (shift(CLS.astype(float), dy, dx, -1) == CLS)
            uq = shift(u, dy, dx); ok = np.isfinite(uq).all(-1) & np.isfinite(w); w = np.where(ok, w, 0)
            num += w[..., None]*np.where(ok[..., None], uq, 0); den += w
    return num/np.maximum(den, 1e-30)[..., None]
def main():
  ds = [load('s16_%d.exr' % s) for s in [1, 2, 3]]
  for which, G, RF in [('emission', GE, REFE), ('scattered', GS, REFS)]:
      best = None
      for ss, h in itertools.product([1, 2, 4, 8], [0.02, 0.05, 0.1, 0.2, 0.5]):
          outs = [oracle(layers(d)[1 if which == 'emission' else 2], G, ss, h) for d in ds]
          e = np.sqrt(np.mean([rmse(o, RF)**2 for o in outs]))
          bd = breakdown(outs[0], RF)
          if best is None or e < best[0]: best = (e, ss, h, bd)
          print(which, 'ss', ss, 'h', h, 'RMSE %.5f' % e, bd, flush=True)
      print('BEST', which, best, flush=True)

if __name__ == '__main__': main()