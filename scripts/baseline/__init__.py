"""Scripts of the Braitenberg baseline (issue 34): its ceiling driver, its pair analysis and
the standing-still check. Its four suites stay in tasks/baseline/."""
