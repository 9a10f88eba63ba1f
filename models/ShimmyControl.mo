package ShimmyControl "Controllers for the shimmy study (thesis chapter 5)"
  block PIDLowPass
    "PID of thesis eq. 5.1 followed by the first-order low-pass of eq. 5.2: u = 1/(1 + T_f s) * kp (1 + 1/(Ti s) + Td s) e; with_I, with_D switch the actions off (PI, PD)"
    parameter Real kp = 1 "proportional gain (units: those of u per unit of e)";
    parameter Real Ti(unit = "s") = 1 "integral time constant (used if with_I)";
    parameter Real Td(unit = "s") = 0.01 "derivative time constant (used if with_D)";
    parameter Real T_f(unit = "s", min = 0) = 1 / 400
      "time constant of the low-pass (eq. 5.2: cut-off 400 rad/s); must be > 0, a small value (1e-5) is a PID without filter for practical purposes";
    parameter Boolean with_I = true "= false: no integral action (PD)";
    parameter Boolean with_D = true "= false: no derivative action (PI)";
    input Real e "control error r - y";
    output Real u "controller output (filtered)";
    Real x_i(start = 0, fixed = true) "integral of the error";
    Real w(start = 0, fixed = true) "filter state without the derivative feed-through";
  protected
    parameter Real gain_I(unit = "1/s") = if with_I then 1 / Ti else 0 "integral gain per kp";
    parameter Real gain_D(unit = "s") = if with_D then Td else 0 "derivative time per kp";
  equation
    // T_f u' + u = kp (e + x_i/Ti + Td e') is realised without differentiating the input:
    // with w = u - kp Td e / T_f, T_f w' = kp (e + x_i/Ti) - u.
    der(x_i) = e;
    T_f * der(w) = kp * (e + gain_I * x_i) - u;
    u = w + kp * gain_D / T_f * e;
    annotation(Documentation(info = "<html>
<p>Thesis eq. 5.1 (ideal PID form) in series with the low-pass of eq. 5.2:</p>
<pre>
  T_f der(u) + u = kp (e + x_i/Ti + Td der(e)),   der(x_i) = e
</pre>
<p>realised as w = u - kp Td e/T_f, T_f der(w) = kp (e + x_i/Ti) - u, so the input e is never
differentiated. Transfer function u/e = kp (1 + 1/(Ti s) + Td s)/(1 + T_f s). With
<code>with_I = false</code> the integral term is dropped (PD; x_i still integrates e but is not
used), with <code>with_D = false</code> the derivative term (PI).</p>
</html>"));
  end PIDLowPass;
end ShimmyControl;
