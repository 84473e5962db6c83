# pvpython png_check.py [--grey] W H FILE...: each FILE is a W x H PNG of house_view.py --no-bar
# that shows the fluid (over 500 coloured pixels: the speed colours, not white or grey) and, with
# --grey, the house parts (over 200 grey pixels). Exit 1 naming the file otherwise.
import sys
from vtkmodules.vtkIOImage import vtkPNGReader

args = sys.argv[1:]
grey = "--grey" in args
args = [a for a in args if a != "--grey"]
w, h, files = int(args[0]), int(args[1]), args[2:]
bad = 0
for f in files:
    r = vtkPNGReader()
    r.SetFileName(f)
    r.Update()
    img = r.GetOutput()
    dims = img.GetDimensions()
    a = img.GetPointData().GetScalars()
    n = a.GetNumberOfTuples()
    drawn = coloured = greys = 0
    for i in range(n):
        t = a.GetTuple(i)[:3]
        lo, hi = min(t), max(t)
        drawn += lo < 245
        coloured += lo < 245 and hi - lo > 25
        greys += hi - lo < 12 and 60 < hi < 200
    drawn /= float(max(n, 1))
    ok = dims[0] == w and dims[1] == h and coloured > 500 and (not grey or greys > 200)
    print("%s: %dx%d, %.1f %% drawn, %d coloured, %d grey pixels: %s"
          % (f, dims[0], dims[1], 100 * drawn, coloured, greys, "ok" if ok else "BAD"))
    bad += not ok
sys.exit(1 if bad else 0)
