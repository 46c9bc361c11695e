import numpy as np, exrio
import os
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# The renders of run.sh (GLOW_TRIAL_DIR, default out/denoise-classical) and the committed references.
R = os.path.join(os.environ.get('GLOW_TRIAL_DIR', os.path.join(REPO, 'out', 'denoise-classical')), 'r') + '/'
REF = exrio.read(os.path.join(REPO, 'tests/data/default_scene_160x90_4096spp_seed1001.exr'))
REF2 = exrio.read(os.path.join(REPO, 'tests/data/default_scene_160x90_4096spp_seed1002.exr'))
REFRGB = exrio.rgb(REF)
LUM = np.array([0.2126,0.7152,0.0722])
def layers(d):
    b = exrio.rgb(d); e = exrio.rgb(d,'emission.')
    return b, e, b-e
def feats(d):
    def f(k): 
        v = d[k].copy(); v[~np.isfinite(v)] = 0; return v
    F = {}
    F['alb'] = np.stack([f('albedo.R'),f('albedo.G'),f('albedo.B')],-1)
    F['nrm'] = np.stack([f('normal.X'),f('normal.Y'),f('normal.Z')],-1)
    dz = d['depth.Z'].copy(); F['hit'] = np.isfinite(dz).astype(float); dz[~np.isfinite(dz)] = 0; F['dep'] = dz[...,None]
    F['salb'] = np.stack([f('surface.albedo.R'),f('surface.albedo.G'),f('surface.albedo.B')],-1)
    F['snrm'] = np.stack([f('surface.normal.X'),f('surface.normal.Y'),f('surface.normal.Z')],-1)
    sz = d['surface.depth.Z'].copy(); F['shit']=np.isfinite(sz).astype(float); sz[~np.isfinite(sz)] = 0; F['sdep'] = sz[...,None]
    F['var'] = f('variance'); F['evar'] = f('emission.variance'); F['svar'] = f('scattered.variance')
    return F
def load(name): return exrio.read(R+name)
def combine(ds):
    """average of equal-spp buffers; variances of the mean divided accordingly"""
    n = len(ds); out = {}
    for k in ds[0]:
        s = sum(np.nan_to_num(d[k], posinf=np.inf) if 'depth' not in k else d[k] for d in ds)
        if 'variance' in k: out[k] = s / n**2
        elif k == 'samplecount': out[k] = s
        else: out[k] = s / n
    return out
def classes():
    """from the reference: 0 background, 1 glow-touched (some sample hits glow first), 2 plain surface"""
    a = exrio.rgb(REF,'albedo.'); sa = exrio.rgb(REF,'surface.albedo.')
    hit = np.isfinite(REF['depth.Z'])
    glow = hit & (np.abs(a-sa).max(-1) > 1e-4) | hit & (a.max(-1)==0)
    c = np.full(hit.shape, 2); c[~hit] = 0; c[glow] = 1
    return c
CLS = classes()
def report(img, ref=REFRGB):
    e2 = ((img-ref)**2).mean(-1)
    tot = np.sqrt(e2.mean())
    parts = {n: e2[CLS==i].sum()/e2.size for i,n in enumerate(['bg','glow','surf'])}
    return tot, parts
def rmse(a,b=REFRGB): return float(np.sqrt(((a-b)**2).mean()))
_b, _e, _s = layers(REF)
TUBE = (CLS==2) & ((_e@LUM) > 1e-4)
REGIONS = {'bg': CLS==0, 'glow': CLS==1, 'tube/through-glass': TUBE, 'surface': (CLS==2)&~TUBE}
def breakdown(img, ref=REFRGB):
    e2 = ((img-ref)**2).mean(-1)
    return ' '.join('%s %.2e' % (n, e2[m].sum()/e2.size) for n, m in REGIONS.items())
