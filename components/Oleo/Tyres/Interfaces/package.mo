within Oleo.Tyres;
package Interfaces "Base class of the tyres: the pivot flange, the castering kinematics and the moment about the pivot"
  partial model PartialCasterTyre
    "Tyre of a wheel trailing a vertical pivot axis: alpha_kin = psi + (e - a) der(psi)/V, flange_a.tau = -(M_z - e F_y + kappa/V der(psi))"
    import SI = Oleo.Units;

    parameter SI.Velocity V(min = 0) = 100 "Forward (taxiing) velocity, > 0";
    parameter SI.Length e = 0.1 "Caster length: pivot axis to the contact centre, trailing (> 0 behind the pivot)";
    parameter SI.Length a = 0.1
      "Half contact length: the slip is tracked at the leading contact point, e - a behind the pivot (0: at the contact centre)";
    parameter SI.Length sigma(min = 0) = 0.3 "Relaxation length of the tyre";
    parameter Real kappa(unit = "N.m2/rad") = 0
      "Tread-width moment constant: damping moment kappa/V der(psi) (kappa < 0 damps)";

    parameter Boolean use_lateral_shift = false
      "= true: enable the input lateral_shift (a lateral displacement of the ground track under the tyre, the thesis's pulse disturbance)";

    Oleo.Mechanics.Rotational.Interfaces.Flange_a flange_a
      "Pivot: phi is the yaw angle psi of the wheel; the tyre's moment about the pivot acts here (flange_a.tau = -M_pivot)";
    Oleo.Blocks.Interfaces.RealInput lateral_shift(unit = "m") if use_lateral_shift
      "Lateral displacement of the ground track at the leading contact point (positive in the direction of the deflection y)";

    SI.Angle psi "Yaw angle of the wheel plane about the pivot axis, flange_a.phi";
    SI.AngularVelocity omega "Yaw rate, der(psi)";
    SI.Angle alpha_kin "Kinematic slip angle of the leading contact point, psi + (e - a) omega/V";
    SI.Angle alpha "Slip angle of the tyre (relaxed alpha_kin; the tangent of the slip angle, small-angle form)";
    SI.Force F_y "Lateral tyre force at the contact centre (sign of alpha for small slip)";
    SI.Torque M_z "Self-aligning moment about the contact centre (opposes alpha for small slip)";
    SI.Torque M_damp "Tread-width damping moment, kappa/V omega";
    SI.Torque M_pivot "Moment of the tyre on the wheel about the pivot axis, in the direction of psi";

  protected
    Oleo.Blocks.Interfaces.RealInput y_shift(unit = "m")
      "lateral_shift, or 0 without the input (extending classes add y_shift/sigma to the slip)";

  equation
    connect(lateral_shift, y_shift);
    if not use_lateral_shift then
      y_shift = 0;
    end if;
    assert(V > 0, "Oleo.Tyres: the forward velocity V must be > 0 (the tyre laws divide by V)");
    psi = flange_a.phi;
    omega = der(psi);
    alpha_kin = psi + (e - a)*omega/V;
    M_damp = kappa/V*omega;
    M_pivot = M_z - e*F_y + M_damp;
    flange_a.tau = -M_pivot;
    annotation(Documentation(info = "<html>
<p>Interface and kinematics shared by the tyres of <code>Oleo.Tyres</code>. Top view: the
wheel trails the vertical pivot axis by the caster length e and rolls forward at V; psi =
<code>flange_a.phi</code> is the yaw angle of the wheel plane, positive in the direction of
the flange angle. Equations (units SI, angles in rad):</p>
<pre>
  psi       = flange_a.phi
  omega     = der(psi)
  alpha_kin = psi + (e - a) omega / V          kinematic slip of the leading contact point
  M_damp    = (kappa / V) omega                tread-width damping (Somieski's M_4, eq. 2.5)
  M_pivot   = M_z - e F_y + M_damp             tyre moment about the pivot (eq. 2.2 plus M_4)
  flange_a.tau = -M_pivot                      MSL sign: the tyre drives the flange with M_pivot
</pre>
<p><b>Lateral shift.</b> With <code>use_lateral_shift = true</code> the input
<code>lateral_shift</code> = y_g moves the ground track sideways under the leading contact
point (a test-rig belt, or the thesis's pulse disturbance of section 2.4). The contact point
sticks to the track, so its deflection from the wheel plane is y + y_g, where y is the
deflection against the undisturbed track: the extending classes use y + y_g (or
alpha_s + y_g/sigma) in the relaxation and in the force laws. A step in y_g is a step in the
slip, which needs no derivative of the input, so rectangular pulses are fine.</p>
<p>An extending class adds the slip dynamics (one relaxation state and its start value) and
the laws F_y(alpha), M_z(alpha): three equations for alpha, F_y and M_z.</p>
<p>Sign conventions: F_y has the sign of alpha for small slip and acts at the contact centre,
e behind the pivot (moment -e F_y); M_z is about the vertical axis through the contact
centre, positive in the direction of psi (negative for positive alpha: aligning); kappa &lt; 0
damps the yaw motion (Somieski: kappa = -0.15 a^2 c_Falpha F_z).</p>
</html>"));
  end PartialCasterTyre;
end Interfaces;
