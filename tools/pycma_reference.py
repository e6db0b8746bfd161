# Evaluations pycma needs to reach f < 1e-8 on the standard functions: the reference of the
# CMA-ES tests in crates/roadsight/src/optimize/cmaes.rs. Run: pip install cma numpy; python3 tools/pycma_reference.py
import warnings; warnings.filterwarnings("ignore")
import cma, numpy as np, sys
def sphere(x): return float(np.sum(np.asarray(x)**2))
def rosen(x):
    x=np.asarray(x); return float(np.sum(100*(x[1:]-x[:-1]**2)**2+(1-x[:-1])**2))
def rastrigin(x):
    x=np.asarray(x); return float(10*len(x)+np.sum(x**2-10*np.cos(2*np.pi*x)))
cases=[("sphere",sphere,10,"ipop_off"),("rosenbrock",rosen,10,"ipop_off"),("rastrigin",rastrigin,5,"ipop")]
for name,f,n,mode in cases:
    counts=[];ok=0
    for seed in range(1,21):
        np.random.seed(seed)
        opts={'seed':seed,'ftarget':1e-8,'verbose':-9,'maxfevals':2e5,'tolfun':1e-11,'tolx':1e-11}
        x0=(lambda n=n: np.random.uniform(-4,4,n))
        if mode=="ipop":
            res=cma.fmin(f,x0,2.0,opts,restarts=9,incpopsize=2)
        else:
            res=cma.fmin(f,x0,2.0,opts,restarts=0)
        fb,ev=res[1],res[3]
        if fb<1e-8: ok+=1; counts.append(ev)
    print(name,n,"reached",ok,"/20","median evals",int(np.median(counts)) if counts else None,"min",min(counts) if counts else None,"max",max(counts) if counts else None,flush=True)
