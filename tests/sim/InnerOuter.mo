// `outer` elements share the nearest enclosing `inner` one (spec 5.4): the top-level
// world (g = 9.81) for `top_body`, the group's own world (g = 1.62) for the bodies in
// `moon`, wherever in the group they are declared.
model InnerOuter
  model World
    parameter Real g = 9.81;
    Real t = time;
  end World;
  model Body
    outer World world;
    parameter Real m = 2;
    Real f = m * world.g * (1 + world.t);
  end Body;
  model Group
    Body b1(m = 3);
    inner World world(g = 1.62);
    Body b2;
  end Group;
  Body top_body;
  Group moon;
  inner World world;
  annotation(experiment(StopTime = 1));
end InnerOuter;
