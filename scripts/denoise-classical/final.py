# Final comparison of the best settings found by the sweeps (nlm.log, nfor.log, bil_*.log), on more seeds.
import sys, time
from common import *
from filt import *
import nlm_trial as NL, nfor_trial as NF, bil_trial as BI
_, REFE, REFS = layers(REF)
P = [(load('s8_%d.exr'%s), load('s8_%d.exr'%(s+1))) for s in range(101, 117, 2)][:int(sys.argv[1]) if len(sys.argv)>1 else 4]
S16 = [load('s16_%d.exr'%s) for s in range(1, 9)][:2*len(P)]
def summ(name, imgs):
    es = [rmse(o) for o in imgs]; m = np.sqrt(np.mean(np.square(es)))
    e2 = [((o-REFRGB)**2).mean(-1) for o in imgs]
    bd = ' '.join('%s %.1e' % (n, np.mean([x[msk].sum()/x.size for x in e2])) for n, msk in REGIONS.items() if n != 'bg')
    print('%-44s RMSE %.5f  [%s]  MSE by region: %s' % (name, m, ' '.join('%.4f'%e for e in es), bd), flush=True)
summ('raw 16 spp', [exrio.rgb(d) for d in S16])
summ('raw 2x8 spp', [exrio.rgb(combine(p)) for p in P])
summ('raw 256 spp', [exrio.rgb(load('s256_%d.exr'%s)) for s in range(1,5)])
summ('built-in a-trous (glow --denoise), 16 spp', [exrio.rgb(load('d16_%d.exr'%s),'denoised.') for s in range(1, 1+len(S16))])
t=time.time()
summ('dual NL-means, beauty (r5 f3 k0.3)', [NL.run(a, b, 'beauty', 5, 3, 0.3, 1) for a, b in P])
nle = [NL.run(a, b, 'emission', 5, 3, 0.3, 1) for a, b in P]; nls = [NL.run(a, b, 'scattered', 5, 1, 0.3, 1) for a, b in P]
summ('dual NL-means per layer (E r5f3k.3, S r5f1k.3)', [e+s for e, s in zip(nle, nls)])
nfe = [NF.run(a, b, 'emission', 'all', 5, 1, 0.5, 1e-2) for a, b in P]
nfs = [NF.run(a, b, 'scattered', 'all', 5, 1, 0.5, 1e-2) for a, b in P]
summ('NFOR-style per layer (E all r5f1k.5, S all)', [e+s for e, s in zip(nfe, nfs)])
summ('NFOR-style, beauty one layer (all r5f1k.5)', [NF.run(a, b, 'beauty', 'all', 5, 1, 0.5, 1e-2) for a, b in P])
print('(%.0fs)'%(time.time()-t), flush=True)
be = [BI.run16(d, 'emission', ss=3, sn=0.1, sz=0.02, sa=0.05, k=3.0) for d in S16]
bs = [BI.run16(d, 'scattered', ss=1.5, sn=0.3, sz=0.02, sa=0.05, k=None) for d in S16]
summ('joint bilateral per layer, 16 spp', [e+s for e, s in zip(be, bs)])
# hybrid on 2x8: bilateral emission on the combined buffer + NFOR scattered
bec = [BI.run16(combine(p), 'emission', ss=3, sn=0.1, sz=0.02, sa=0.05, k=3.0) for p in P]
summ('hybrid 2x8: bilateral E + NFOR S', [e+s for e, s in zip(bec, nfs)])
summ('hybrid 2x8: NFOR E + NL-means S', [e+s for e, s in zip(nfe, nls)])
nfe3 = [NF.run(a, b, 'emission', 'all', 5, 1, 0.3, 1e-2) for a, b in P]
nfs3 = [NF.run(a, b, 'scattered', 'all', 5, 1, 0.3, 1e-2) for a, b in P]
summ('NFOR-style per layer, k=0.3 both', [e+s for e, s in zip(nfe3, nfs3)])
for n, L, RF in [('NFOR E k.5', nfe, REFE), ('NFOR E k.3', nfe3, REFE), ('NFOR S k.5', nfs, REFS), ('NFOR S k.3', nfs3, REFS), ('NLM E', nle, REFE), ('NLM S', nls, REFS), ('bil E (2x8)', bec, REFE)]:
    print('  layer', n, 'RMSE %.5f' % np.sqrt(np.mean([rmse(o, RF)**2 for o in L])))
