within;
package Modelica "A minimal stand-in for the parts of the Modelica Standard Library that plain models use most: constants and SI types. A real MSL given with --lib or OLEO_PATH comes first on the search path and replaces it."
  package Constants "Mathematical and physical constants (CODATA 2018 values)"
    final constant Real pi = 3.14159265358979323846;
    final constant Real e = 2.71828182845904523536;
    final constant Real eps = 2.220446049250313e-16 "machine epsilon";
    final constant Real small = 1e-60;
    final constant Real inf = 1e60;
    final constant Real D2R(unit = "rad/deg") = pi / 180 "degrees to radians";
    final constant Real R2D(unit = "deg/rad") = 180 / pi "radians to degrees";
    final constant Real g_n(unit = "m/s2") = 9.80665 "standard gravity";
    final constant Real c(unit = "m/s") = 299792458 "speed of light";
    final constant Real R(unit = "J/(mol.K)") = 8.314462618 "molar gas constant";
    final constant Real sigma(unit = "W/(m2.K4)") = 5.670374419e-8 "Stefan-Boltzmann constant";
    final constant Real k(unit = "J/K") = 1.380649e-23 "Boltzmann constant";
    final constant Real N_A(unit = "1/mol") = 6.02214076e23 "Avogadro constant";
    final constant Real mu_0(unit = "N/A2") = 1.25663706212e-6 "magnetic constant";
    final constant Real epsilon_0(unit = "F/m") = 8.8541878128e-12 "electric constant";
    final constant Real T_zero(unit = "degC") = -273.15 "absolute zero in degree Celsius";
  end Constants;

  package Units "SI units"
    package SI "SI types (a subset of Modelica.Units.SI)"
    type Angle = Real(final quantity = "Angle", final unit = "rad", displayUnit = "deg");
    type AngularVelocity = Real(final quantity = "AngularVelocity", final unit = "rad/s");
    type AngularAcceleration = Real(final quantity = "AngularAcceleration", final unit = "rad/s2");
    type Torque = Real(final quantity = "Torque", final unit = "N.m");
    type Inertia = Real(final quantity = "MomentOfInertia", final unit = "kg.m2", min = 0);
    type MomentOfInertia = Real(final quantity = "MomentOfInertia", final unit = "kg.m2", min = 0);
    type RotationalSpringConstant = Real(final quantity = "RotationalSpringConstant", final unit = "N.m/rad");
    type RotationalDampingConstant = Real(final quantity = "RotationalDampingConstant", final unit = "N.m.s/rad");
    type Position = Real(final quantity = "Length", final unit = "m");
    type Distance = Real(final quantity = "Length", final unit = "m", min = 0);
    type Length = Real(final quantity = "Length", final unit = "m");
    type Height = Real(final quantity = "Length", final unit = "m");
    type Radius = Real(final quantity = "Length", final unit = "m", min = 0);
    type Diameter = Real(final quantity = "Length", final unit = "m", min = 0);
    type Velocity = Real(final quantity = "Velocity", final unit = "m/s");
    type Acceleration = Real(final quantity = "Acceleration", final unit = "m/s2");
    type Force = Real(final quantity = "Force", final unit = "N");
    type Mass = Real(final quantity = "Mass", final unit = "kg", min = 0);
    type TranslationalSpringConstant = Real(final quantity = "TranslationalSpringConstant", final unit = "N/m");
    type TranslationalDampingConstant = Real(final quantity = "TranslationalDampingConstant", final unit = "N.s/m");
    type Time = Real(final quantity = "Time", final unit = "s");
    type Frequency = Real(final quantity = "Frequency", final unit = "Hz");
    type AngularFrequency = Real(final quantity = "AngularFrequency", final unit = "rad/s");
    type Pressure = Real(final quantity = "Pressure", final unit = "Pa", displayUnit = "bar");
    type AbsolutePressure = Real(final quantity = "Pressure", final unit = "Pa", min = 0, displayUnit = "bar");
    type VolumeFlowRate = Real(final quantity = "VolumeFlowRate", final unit = "m3/s");
    type MassFlowRate = Real(final quantity = "MassFlowRate", final unit = "kg/s");
    type Volume = Real(final quantity = "Volume", final unit = "m3");
    type Area = Real(final quantity = "Area", final unit = "m2");
    type Density = Real(final quantity = "Density", final unit = "kg/m3", min = 0);
    type DynamicViscosity = Real(final quantity = "DynamicViscosity", final unit = "Pa.s", min = 0);
    type KinematicViscosity = Real(final quantity = "KinematicViscosity", final unit = "m2/s", min = 0);
    type BulkModulus = Real(final quantity = "Pressure", final unit = "Pa");
    type Voltage = Real(final quantity = "ElectricPotential", final unit = "V");
    type Current = Real(final quantity = "ElectricCurrent", final unit = "A");
    type Resistance = Real(final quantity = "Resistance", final unit = "Ohm");
    type Capacitance = Real(final quantity = "Capacitance", final unit = "F", min = 0);
    type Inductance = Real(final quantity = "Inductance", final unit = "H");
    type Power = Real(final quantity = "Power", final unit = "W");
    type Energy = Real(final quantity = "Energy", final unit = "J");
    type Work = Real(final quantity = "Work", final unit = "J");
    type Temperature = Real(final quantity = "ThermodynamicTemperature", final unit = "K", min = 0);
    end SI;

    package NonSI "Non SI-units (a subset of Modelica.Units.NonSI)"
    type Temperature_degC = Real(final quantity = "ThermodynamicTemperature", final unit = "degC") "Absolute temperature in degree Celsius";
    type Angle_deg = Real(final quantity = "Angle", final unit = "deg") "Angle in degree";
    type AngularVelocity_rpm = Real(final quantity = "AngularVelocity", final unit = "rev/min") "Angular velocity in revolutions per minute";
    type Pressure_bar = Real(final quantity = "Pressure", final unit = "bar") "Absolute pressure in bar";
    end NonSI;

    package Conversions "Conversions between SI and non-SI units (a subset of Modelica.Units.Conversions): the unit-clean way to write a value given in rpm, deg, degC or bar"
    function from_rpm "Convert from revolutions per minute to radian per second"
      input NonSI.AngularVelocity_rpm rpm "Value in revolutions per minute";
      output SI.AngularVelocity rs "Value in radian per second";
    algorithm
      rs := (Modelica.Constants.pi/30)*rpm;
    end from_rpm;
    function to_rpm "Convert from radian per second to revolutions per minute"
      input SI.AngularVelocity rs "Value in radian per second";
      output NonSI.AngularVelocity_rpm rpm "Value in revolutions per minute";
    algorithm
      rpm := (30/Modelica.Constants.pi)*rs;
    end to_rpm;
    function from_deg "Convert from degree to radian"
      input NonSI.Angle_deg degree "Value in degree";
      output SI.Angle radian "Value in radian";
    algorithm
      radian := (Modelica.Constants.pi/180.0)*degree;
    end from_deg;
    function to_deg "Convert from radian to degree"
      input SI.Angle radian "Value in radian";
      output NonSI.Angle_deg degree "Value in degree";
    algorithm
      degree := (180.0/Modelica.Constants.pi)*radian;
    end to_deg;
    function from_degC "Convert from degree Celsius to kelvin"
      input NonSI.Temperature_degC Celsius "Value in degree Celsius";
      output SI.Temperature Kelvin "Value in kelvin";
    algorithm
      Kelvin := Celsius - Modelica.Constants.T_zero;
    end from_degC;
    function to_degC "Convert from kelvin to degree Celsius"
      input SI.Temperature Kelvin "Value in kelvin";
      output NonSI.Temperature_degC Celsius "Value in degree Celsius";
    algorithm
      Celsius := Kelvin + Modelica.Constants.T_zero;
    end to_degC;
    function from_bar "Convert from bar to Pascal"
      input NonSI.Pressure_bar bar "Value in bar";
      output SI.Pressure Pascal "Value in Pascal";
    algorithm
      Pascal := 1e5*bar;
    end from_bar;
    function to_bar "Convert from Pascal to bar"
      input SI.Pressure Pascal "Value in Pascal";
      output NonSI.Pressure_bar bar "Value in bar";
    algorithm
      bar := Pascal/1e5;
    end to_bar;
    end Conversions;
  end Units;

  package SIunits "The same types under their MSL 3.x name"
  type Angle = Real(final quantity = "Angle", final unit = "rad", displayUnit = "deg");
  type AngularVelocity = Real(final quantity = "AngularVelocity", final unit = "rad/s");
  type AngularAcceleration = Real(final quantity = "AngularAcceleration", final unit = "rad/s2");
  type Torque = Real(final quantity = "Torque", final unit = "N.m");
  type Inertia = Real(final quantity = "MomentOfInertia", final unit = "kg.m2", min = 0);
  type MomentOfInertia = Real(final quantity = "MomentOfInertia", final unit = "kg.m2", min = 0);
  type RotationalSpringConstant = Real(final quantity = "RotationalSpringConstant", final unit = "N.m/rad");
  type RotationalDampingConstant = Real(final quantity = "RotationalDampingConstant", final unit = "N.m.s/rad");
  type Position = Real(final quantity = "Length", final unit = "m");
  type Distance = Real(final quantity = "Length", final unit = "m", min = 0);
  type Length = Real(final quantity = "Length", final unit = "m");
  type Height = Real(final quantity = "Length", final unit = "m");
  type Radius = Real(final quantity = "Length", final unit = "m", min = 0);
  type Diameter = Real(final quantity = "Length", final unit = "m", min = 0);
  type Velocity = Real(final quantity = "Velocity", final unit = "m/s");
  type Acceleration = Real(final quantity = "Acceleration", final unit = "m/s2");
  type Force = Real(final quantity = "Force", final unit = "N");
  type Mass = Real(final quantity = "Mass", final unit = "kg", min = 0);
  type TranslationalSpringConstant = Real(final quantity = "TranslationalSpringConstant", final unit = "N/m");
  type TranslationalDampingConstant = Real(final quantity = "TranslationalDampingConstant", final unit = "N.s/m");
  type Time = Real(final quantity = "Time", final unit = "s");
  type Frequency = Real(final quantity = "Frequency", final unit = "Hz");
  type AngularFrequency = Real(final quantity = "AngularFrequency", final unit = "rad/s");
  type Pressure = Real(final quantity = "Pressure", final unit = "Pa", displayUnit = "bar");
  type AbsolutePressure = Real(final quantity = "Pressure", final unit = "Pa", min = 0, displayUnit = "bar");
  type VolumeFlowRate = Real(final quantity = "VolumeFlowRate", final unit = "m3/s");
  type MassFlowRate = Real(final quantity = "MassFlowRate", final unit = "kg/s");
  type Volume = Real(final quantity = "Volume", final unit = "m3");
  type Area = Real(final quantity = "Area", final unit = "m2");
  type Density = Real(final quantity = "Density", final unit = "kg/m3", min = 0);
  type DynamicViscosity = Real(final quantity = "DynamicViscosity", final unit = "Pa.s", min = 0);
  type KinematicViscosity = Real(final quantity = "KinematicViscosity", final unit = "m2/s", min = 0);
  type BulkModulus = Real(final quantity = "Pressure", final unit = "Pa");
  type Voltage = Real(final quantity = "ElectricPotential", final unit = "V");
  type Current = Real(final quantity = "ElectricCurrent", final unit = "A");
  type Resistance = Real(final quantity = "Resistance", final unit = "Ohm");
  type Capacitance = Real(final quantity = "Capacitance", final unit = "F", min = 0);
  type Inductance = Real(final quantity = "Inductance", final unit = "H");
  type Power = Real(final quantity = "Power", final unit = "W");
  type Energy = Real(final quantity = "Energy", final unit = "J");
  type Work = Real(final quantity = "Work", final unit = "J");
  type Temperature = Real(final quantity = "ThermodynamicTemperature", final unit = "K", min = 0);
  end SIunits;
end Modelica;
