"""The paper's own figures: Table 1, iterations to converge at n robots, without collision
detection (its Fig. 11) and with it (its Fig. 12). Table 1 and the plots put ours beside them."""

PAPER = {15: (132, 138), 30: (155, 230), 45: (174, 1252), 60: (196, 2960)}
