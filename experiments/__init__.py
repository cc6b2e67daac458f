"""The paper's experiments (Fang et al., RAS 2019, sec. 6.2–6.3) as runnable scripts.

Each module has a `run(...)` that returns the figures as data (tests/experiments asserts
their qualitative outcome) and a `main()` that prints them and saves plots:

    python experiments/fig9.py              # sec. 6.3, fig. 9 on COMAN (--robot: another arm)
    python experiments/fig9_two_arms.py     # the same text on COMAN and Centauro
    python experiments/sec62.py             # sec. 6.2, figs. 7–8, QP vs RRT on Centauro
    python experiments/fig10_12.py          # sec. 6.3, figs. 10–12, column: A²ML vs GPM

See experiments/README.md for the set-ups (start configurations, obstacles) and why.
"""
