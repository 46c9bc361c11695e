import numpy as np
def shift(a, dy, dx, fill=np.nan):
    """out[y,x] = a[y+dy, x+dx] (fill outside)"""
    H, W = a.shape[:2]
    out = np.full_like(a, fill, dtype=float)
    ys = slice(max(0,-dy), min(H, H-dy)); xs = slice(max(0,-dx), min(W, W-dx))
    ys2 = slice(max(0,dy), min(H, H+dy)); xs2 = slice(max(0,dx), min(W, W+dx))
    out[ys, xs] = a[ys2, xs2]
    return out
def box(a, r):
    """mean over (2r+1)^2 window, ignoring NaN; a is (H,W)"""
    if r == 0: return a
    v = np.isfinite(a); z = np.where(v, a, 0.0)
    def cs(x):
        p = np.pad(x, ((r+1, r), (r+1, r)))
        c = p.cumsum(0).cumsum(1)
        return c[2*r+1:, 2*r+1:] - c[:-2*r-1, 2*r+1:] - c[2*r+1:, :-2*r-1] + c[:-2*r-1, :-2*r-1]
    n = cs(v.astype(float)); s = cs(z)
    return s / np.maximum(n, 1)
def boxrect(a, ry, rx):
    """separable box mean with NaN ignore, different radii"""
    v = np.isfinite(a); z = np.where(v, a, 0.0)
    def c1(x, r, ax):
        if r == 0: return x
        p = np.pad(x, [(r+1, r) if i==ax else (0,0) for i in range(2)])
        c = p.cumsum(ax)
        if ax == 0: return c[2*r+1:] - c[:-2*r-1]
        return c[:, 2*r+1:] - c[:, :-2*r-1]
    n = c1(c1(v.astype(float), ry, 0), rx, 1); s = c1(c1(z, ry, 0), rx, 1)
    return s / np.maximum(n, 1)

def nlmeans(u, v, guide_u=None, guide_v=None, r=10, f=1, k=0.45, alpha=1.0, eps=1e-10, mask=None, cls=None, fy=None, fx=None):
    """Rousselle et al. 2012 NL-means. u: (H,W,C) image to filter, v: (H,W,C) variance of its mean.
    guide_u/guide_v: the buffer the weights are computed from (cross filtering); default u,v.
    cls: optional (H,W) int class map; no weights across classes."""
    if guide_u is None: guide_u, guide_v = u, v
    H, W, C = u.shape
    num = np.zeros_like(u); den = np.zeros((H, W))
    fy = f if fy is None else fy; fx = f if fx is None else fx
    for dy in range(-r, r+1):
        for dx in range(-r, r+1):
            gq = shift(guide_u, dy, dx); vq = shift(guide_v, dy, dx)
            d = ((guide_u - gq)**2 - alpha*(guide_v + np.minimum(guide_v, vq))) / (eps + k*k*(guide_v + vq))
            d = d.mean(-1)
            d = boxrect(d, fy, fx) if (fy or fx) else d
            w = np.exp(-np.maximum(d, 0)); w[~np.isfinite(w)] = 0
            if cls is not None: w = w * (shift(cls.astype(float), dy, dx, -1) == cls)
            uq = shift(u, dy, dx); ok = np.isfinite(uq).all(-1); w = w*ok
            num += w[..., None] * np.where(ok[..., None], uq, 0); den += w
    return num / np.maximum(den, 1e-30)[..., None]

def regression(c, F, w_fn, r=7, lam=1e-3, collaborative=True):
    """first-order weighted regression of c (H,W,C) on features F (H,W,K) in (2r+1)^2 windows.
    w_fn(dy,dx) -> (H,W) weight of pixel p+d for the window at p."""
    H, W, C = c.shape; K = F.shape[-1]
    A = np.zeros((H, W, K+1, K+1)); B = np.zeros((H, W, K+1, C))
    ws = {}
    for dy in range(-r, r+1):
        for dx in range(-r, r+1):
            w = w_fn(dy, dx); Fq = shift(F, dy, dx); cq = shift(c, dy, dx)
            ok = np.isfinite(Fq).all(-1) & np.isfinite(cq).all(-1) & np.isfinite(w)
            w = np.where(ok, w, 0); ws[(dy,dx)] = w
            x = np.concatenate([np.ones((H,W,1)), np.where(ok[...,None], Fq - F, 0)], -1)
            A += w[..., None, None] * x[..., :, None] * x[..., None, :]
            B += w[..., None, None] * x[..., :, None] * np.where(ok[...,None], cq, 0)[..., None, :]
    reg = lam * np.eye(K+1); reg[0,0] = 0
    A = A + reg * (A[..., :1, :1] + 1e-12)
    beta = np.linalg.solve(A.reshape(-1,K+1,K+1), B.reshape(-1,K+1,C)).reshape(H,W,K+1,C)
    if not collaborative: return beta[..., 0, :]
    num = np.zeros_like(c); den = np.zeros((H,W))
    for (dy,dx), w in ws.items():
        # window at p = q - d covers q with weight w_p(d); here we index by q
        wq = shift(w, -dy, -dx, 0.0); bp = shift(beta, -dy, -dx, 0.0); Fp = shift(F, -dy, -dx, 0.0)
        x = np.concatenate([np.ones((H,W,1)), F - Fp], -1)
        est = np.einsum('hwk,hwkc->hwc', x, bp)
        ok = np.isfinite(est).all(-1); wq = np.where(ok, wq, 0)
        num += wq[...,None] * np.where(ok[...,None], est, 0); den += wq
    return num / np.maximum(den, 1e-30)[..., None]
