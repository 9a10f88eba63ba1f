// oleo: check $FILE
// exit: 1
// code: E208
// at: 10:20
// message: a package may only contain classes and constants
// message: declare it `constant Real gain`
// what: packages hold classes and constants only (spec 4.7): a parameter in a package is an error
model PackageParameterUse
  package Settings
    parameter Real gain = 2;
  end Settings;
  Real y = Settings.gain;
end PackageParameterUse;
