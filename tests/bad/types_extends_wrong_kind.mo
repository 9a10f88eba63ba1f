// oleo: check $FILE
// exit: 1
// code: E208
// at: 13:13
// message: the connector `Flange` cannot extend the model `Mass`
// what: the kind of a base class must suit the derived class (spec 7.1.3): a connector cannot extend a model
model ConnectorFromModel
  model Mass
    Real s;
    Real v = der(s);
  end Mass;
  connector Flange
    extends Mass;
  end Flange;
  Flange f;
end ConnectorFromModel;
