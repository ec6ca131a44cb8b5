"""[ZhaChen, §5.2, Example 1]: the planar 3R arm's most dexterous path, and its published coefficients."""

from motionstack.optimize.examples import check_published_coefficients, planar3r_example

result = planar3r_example(starts=20)
print(result)
print("a:", [round(v, 5) for v in result.coefficients["x"]])
print("b:", [round(v, 5) for v in result.coefficients["y"]])
chk = check_published_coefficients()
print(f"published Table 1: end point {chk.end_point}, F = {chk.objective:.4f}; with its end fixed F = {chk.repaired_objective:.4f}")
