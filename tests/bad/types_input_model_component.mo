// oleo: check $FILE
// exit: 1
// code: E208
// at: 11:3
// message: `parameter` cannot be applied to `m`, a component of the model `Mass`
// what: variability and causality prefixes do not apply to model components (spec 4.4.2.2)
model ParameterModel
  model Mass
    Real s = 1;
  end Mass;
  parameter Mass m;
end ParameterModel;
