// oleo: check $FILE
// exit: 1
// code: E212
// at: 9:49
// message: flange `sensor.flange` is connected to nothing: its potential `phi` is not determined
// message: connect `sensor.flange` to the rest of the system, or fix it
// what: an angle sensor measuring nothing: the open flange is named at the component, not a library equation
model M
  Oleo.Mechanics.Rotational.Sensors.AngleSensor sensor;
  Real y;
equation
  y = 2*sensor.phi;
end M;
