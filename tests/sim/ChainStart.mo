model ChainStart "20 masses on springs from a wall, each spring started stretched by 1 mm and at rest, and the algebraic forces found by initialisation (Oleo.Mechanics.Translational; relative states, so index reduction and dummy derivatives take part)"
  import Oleo.Mechanics.Translational.Components.*;
  parameter Integer N = 20;
  Fixed wall;
  SpringDamper spring[N](each c = 1e4, each d = 2,
    s_rel(each start = 1e-3, each fixed = true), v_rel(each start = 0, each fixed = true));
  Mass mass[N](each m = 1);
equation
  connect(wall.flange, spring[1].flange_a);
  for i in 1:N loop
    connect(spring[i].flange_b, mass[i].flange_a);
  end for;
  for i in 1:N - 1 loop
    connect(mass[i].flange_b, spring[i + 1].flange_a);
  end for;
  annotation(experiment(StopTime = 0.1, Interval = 0.01, Tolerance = 1e-6));
end ChainStart;
