# How long a learned denoiser's forward pass alone takes on this machine, against issue 5's
# 100 ms for 960x540 (docs/denoiser.md, "A learned filter"): 11 input channels (beauty, albedo,
# normal, depth, variance), float32, 2 threads, no autograd, untrained weights (the cost does not
# depend on them). Medians of 5.
#   /usr/bin/python3 scripts/learned-denoiser-cost.py      (needs python3-torch, Debian's 1.13)
import time, statistics, torch, torch.nn as nn, torch.nn.functional as F
torch.set_num_threads(2)
H, W, C = 540, 960, 11
def conv(i, o): return nn.Sequential(nn.Conv2d(i, o, 3, padding=1), nn.ReLU(inplace=True))
class Plain(nn.Module):
    def __init__(s, width, depth):
        super().__init__(); s.body = nn.Sequential(conv(C, width), *[conv(width, width) for _ in range(depth - 2)], nn.Conv2d(width, 3, 3, padding=1))
    def forward(s, x): return s.body(x)
class UNet(nn.Module):  # OIDN's layout (enc 32,48,64,80,96; two convs per decoder level), roughly
    def __init__(s):
        super().__init__()
        s.e0 = nn.Sequential(conv(C, 32), conv(32, 32)); s.e1 = conv(32, 48); s.e2 = conv(48, 64); s.e3 = conv(64, 80); s.e4 = conv(80, 96)
        s.d3 = nn.Sequential(conv(96 + 64, 112), conv(112, 112)); s.d2 = nn.Sequential(conv(112 + 48, 96), conv(96, 96))
        s.d1 = nn.Sequential(conv(96 + 32, 64), conv(64, 64)); s.d0 = nn.Sequential(conv(64 + C, 64), conv(64, 32)); s.out = nn.Conv2d(32, 3, 3, padding=1)
    def forward(s, x):
        p = F.max_pool2d
        x0 = s.e0(x); x1 = s.e1(p(x0, 2)); x2 = s.e2(p(x1, 2)); x3 = s.e3(p(x2, 2)); x4 = s.e4(p(x3, 2))
        up = lambda a, b: torch.cat([F.interpolate(a, size=b.shape[-2:]), b], 1)
        y = s.d3(up(x4, x2)); y = s.d2(up(y, x1)); y = s.d1(up(y, x0)); y = s.d0(up(y, x)); return s.out(y)
x = torch.rand(1, C, H, W)
for name, net in [('plain 3 layers x 16 ch', Plain(16, 3)), ('plain 6 layers x 32 ch', Plain(32, 6)), ('U-Net, OIDN-like widths', UNet())]:
    net.eval(); ts = []
    with torch.no_grad():
        net(x)
        for _ in range(5):
            t = time.perf_counter(); net(x); ts.append(time.perf_counter() - t)
    params = sum(p.numel() for p in net.parameters())
    print('%-26s %8.0f ms median  (%d parameters)' % (name, 1000 * statistics.median(ts), params), flush=True)
