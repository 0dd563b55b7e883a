"""The paper's rule on one robot, with its memory as rows of arrays and its round compiled.

The same decisions as ``controllers/sorting`` and ``controllers/robot.py`` (a test checks
them message by message), written so that a round of 10,000 robots is one compiled loop:
each robot's kernel is called with its own memory row, the messages it heard and its own
sensor readings, and nothing else (``robot.py``).
"""
