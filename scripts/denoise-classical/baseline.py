from common import *
print('classes: bg %d glow %d surf %d' % tuple((CLS==i).sum() for i in range(3)))
print('ref2 vs ref', rmse(exrio.rgb(REF2)))
_, E, S = layers(REF)
def show(name, ds):
    rs=[]; 
    for d in ds:
        b,e,s = layers(d); t,p = report(b)
        rs.append((t, rmse(e,E), rmse(s,S), p['bg'], p['glow'], p['surf']))
    r = np.array(rs); m = np.sqrt((r**2).mean(0))  # rms-average
    print('%-14s RMSE %.5f  (per-seed %s) emisRMSE %.5f scatRMSE %.5f  MSE share bg %.2e glow %.2e surf %.2e' % (name, m[0], ' '.join('%.4f'%x for x in r[:,0]), m[1], m[2], *(r[:,3:].mean(0))))
show('raw16', [load('s16_%d.exr'%s) for s in range(1,9)])
show('raw2x8', [combine([load('s8_%d.exr'%s), load('s8_%d.exr'%(s+1))]) for s in range(101,117,2)])
show('raw256', [load('s256_%d.exr'%s) for s in range(1,5)])
import os
n1 = sorted(f for f in os.listdir(R) if f.startswith('s1_') and f.endswith('.exr'))
sets = [n1[i:i+16] for i in range(0,len(n1)-15,16)]
if sets: show('raw16x1', [combine([load(f) for f in s]) for s in sets])
