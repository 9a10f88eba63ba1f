// oleo: check $FILE
// exit: 1
// code: E208
// at: 12:10
// message: a connector cannot have protected elements
// what: a connector is all interface (spec 4.7): no protected section
model ConnectorHidden
  connector Port
    Real v;
    flow Real i;
  protected
    Real hidden;
  end Port;
  Port port;
equation
  port.v = 1;
end ConnectorHidden;
