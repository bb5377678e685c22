"""Cost of the generated C search for the maximum stable gain of the act-and-wait
model (forcestab_act_and_wait_max_stable_P) and of one Schur–Cohn verdict, called
through ctypes; prints microseconds per call. Run: python benchmarks/act_and_wait_search.py"""
import ctypes
import time

from derive import runtime

lib = ctypes.CDLL(str(runtime.compile_c("act_and_wait")))
search = lib.forcestab_act_and_wait_max_stable_P_double
search.restype = ctypes.c_int
search.argtypes = [ctypes.c_double] * 4 + [ctypes.POINTER(ctypes.c_double)] * 3
stable = lib.forcestab_act_and_wait_stable_double
stable.restype = ctypes.c_int
stable.argtypes = [ctypes.c_double] * 5 + [ctypes.POINTER(ctypes.c_double)]
lo, hi, star, out = ctypes.c_double(), ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
for period in (1.0, 2.0):
    n = 2000
    start = time.perf_counter()
    for i in range(n):
        search(0.01 + 0.24 * i / n, 1.57, period, 1.0, ctypes.byref(lo), ctypes.byref(hi), ctypes.byref(star))
    per_search = (time.perf_counter() - start) / n
    start = time.perf_counter()
    for i in range(n):
        stable(0.01 + 0.24 * i / n, 1.57, 5.0, period, 1.0, ctypes.byref(out))
    per_verdict = (time.perf_counter() - start) / n
    print(f"K = {period:g}: max_stable_P {1e6 * per_search:.1f} us/call, stable {1e6 * per_verdict:.2f} us/call "
          "(ctypes overhead included)")
