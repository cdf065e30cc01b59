"""Scripts of the φ test (issue 32, pre-registered in results/phi/RULE.md): its seed-block
driver and its analysis. Its four suites stay in tasks/phi/."""
