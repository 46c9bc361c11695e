import numpy as np, subprocess, os, re
CACHE = os.path.join(os.environ.get('GLOW_TRIAL_DIR', os.path.join(
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), 'out', 'denoise-classical')), 'cache')
def read(path):
    """returns dict channel-> (H,W) float64 array; cached as .npz in CACHE (never beside the EXR)"""
    os.makedirs(CACHE, exist_ok=True)
    cache = os.path.join(CACHE, os.path.basename(path) + '.npz')
    if os.path.exists(cache) and os.path.getmtime(cache) > os.path.getmtime(path):
        z = np.load(cache); return {k: z[k] for k in z.files}
    info = subprocess.run(['oiiotool','--info','-v',path],capture_output=True,text=True).stdout
    chans = [c.strip() for c in re.search(r'channel list: (.*)', info).group(1).split(',')]
    m = re.search(r'(\d+) x\s+(\d+)', info); W, H = int(m.group(1)), int(m.group(2))
    tmp = cache + '.tmp.fits'
    subprocess.run(['oiiotool', path, '--eraseattrib', '.*', '-d', 'float', '-o', tmp], check=True)
    b = open(tmp,'rb').read(); os.remove(tmp)
    n = len(chans)*W*H*4
    # parse header to find END card
    off = 0
    while True:
        blk = b[off:off+2880]; off += 2880
        if any(blk[i:i+80].startswith(b'END ') or blk[i:i+80]==b'END'+b' '*77 for i in range(0,2880,80)): break
    a = np.frombuffer(b[off:off+n], dtype='>f4').astype(np.float64).reshape(H, W, len(chans))
    a = a[::-1]  # FITS is bottom-up
    d = flat_names({c: a[:,:,i].copy() for i,c in enumerate(chans)})
    np.savez(cache, **d)
    return d
# glow render's layered names (docs/renderer.md "EXR layers") as the flat names these scripts use;
# a miss's depth (1e10 in the file) becomes inf again, as readExr does.
PASSES = {'Depth': 'depth.', 'Normal': 'normal.', 'Denoising Albedo': 'albedo.', 'Emit': 'emission.',
          'Surface Albedo': 'surface.albedo.', 'Surface Normal': 'surface.normal.', 'Surface Depth': 'surface.depth.'}
SCALARS = {'Variance': 'variance', 'Emit Variance': 'emission.variance', 'Scattered Variance': 'scattered.variance',
           'Sample Count': 'samplecount'}
def flat_names(d):
    if not any(k.startswith('ViewLayer.') for k in d): return d
    denoised = 'ViewLayer.Noisy Image.R' in d
    out = {}
    for k, v in d.items():
        _, p, c = k.split('.')
        if p == 'Combined': out[('denoised.' if denoised else '') + c] = v
        elif p == 'Noisy Image': out[c] = v
        elif p in SCALARS: out[SCALARS[p]] = v
        else: out[PASSES[p] + c] = np.where(v >= 1e10, np.inf, v) if p.endswith('Depth') else v
    return out
def rgb(d, pre=''):
    return np.stack([d[pre+'R'], d[pre+'G'], d[pre+'B']], -1)
def rmse(a, b, mask=None):
    e = (a-b)**2
    if mask is not None: e = e[mask]
    return float(np.sqrt(np.mean(e)))
