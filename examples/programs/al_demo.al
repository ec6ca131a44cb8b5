-- The AL forms of [Niku, §5.7] (after Craig, Introduction to Robotics). The frames A, B, C
-- and D come from al_demo_positions.yaml; the arm starts at A.
move ARM to A;
move ARM to C with duration = 3*seconds;              -- joint space, 3 s
move ARM to A;                                         -- default speed
move ARM to C linearly with duration = 3*seconds;     -- Cartesian straight line
move ARM to A;
move ARM to C via B, A, D;                             -- joint-space via points
move ARM to A;
move ARM to C via B with duration = 6*seconds;        -- 6 s in all, split by the system
move ARM to A;
move ARM to C via B where duration = 3*seconds;       -- the segment to B lasts 3 s
