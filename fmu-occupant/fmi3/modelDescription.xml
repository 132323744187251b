<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="occupant" instantiationToken="{ccc5498d-fded-75de-a385-28ec9accc118}" description="Three-mass occupant (lower body, middle body, head and neck) on a two-spring seat belt, driven by the vehicle motion" author="crash co-simulation FMUs project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2cs 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="occupant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m/s3"><BaseUnit m="1" s="-3"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="rad/s3"><BaseUnit s="-3" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m/s3" unit="m/s3"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="rad/s3" unit="rad/s3"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: calls that went through but deserve attention"/>
    <Category name="logStatusError" description="Errors: refused calls and model failures, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance is unusable (for example after a panic)"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose; off unless loggingOn)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="53" description="Simulation time (the independent variable)" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="x" valueReference="0" description="Vehicle CG longitudinal position (forward positive)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="v" valueReference="1" description="Vehicle CG longitudinal velocity" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="z" valueReference="2" description="Vehicle CG heave from static equilibrium (up positive)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="z_dot" valueReference="3" description="Vehicle heave velocity" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="z_ddot" valueReference="4" description="Vehicle heave acceleration" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="theta" valueReference="5" description="Vehicle pitch angle (nose-down positive)" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="theta_dot" valueReference="6" description="Vehicle pitch rate" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="theta_ddot" valueReference="7" description="Vehicle pitch acceleration" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="a" valueReference="8" description="Vehicle CG longitudinal acceleration (forward positive; drives the occupant)" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="x1" valueReference="9" description="Lower-body absolute longitudinal position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x1_dot" valueReference="10" description="Lower-body velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="x1_ddot" valueReference="11" description="Lower-body acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="theta2" valueReference="12" description="Middle-body angle from the vertical (forward positive)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="theta2_dot" valueReference="13" description="Middle-body angular rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="theta2_ddot" valueReference="14" description="Middle-body angular acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="theta3" valueReference="15" description="Upper-body (head and neck) angle from the vertical (forward positive)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="theta3_dot" valueReference="16" description="Upper-body angular rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="theta3_ddot" valueReference="17" description="Upper-body angular acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="neck_angle" valueReference="18" description="Relative angle theta3 - theta2" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="neck_angle_ddot" valueReference="19" description="Relative angular acceleration theta3'' - theta2''" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="lower_body_displacement" valueReference="20" description="Lower-body displacement relative to the vehicle, x1 - x (the lower belt stretch)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="upper_belt_stretch" valueReference="21" description="Upper belt stretch (eq 22b)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="head_displacement" valueReference="22" description="Forward travel of the upper-body CG relative to the vehicle CG translation since the start" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="belt_force_lower" valueReference="23" description="Lower belt spring + damper force, positive when restraining" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="belt_force_upper" valueReference="24" description="Upper belt spring + damper force, positive when restraining" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="head_acceleration" valueReference="25" description="Resultant absolute acceleration of the upper-body CG (vehicle heave included, gravity not)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="chest_acceleration" valueReference="26" description="Resultant absolute acceleration of the middle-body CG (vehicle heave included, gravity not)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="energy_kinetic" valueReference="27" description="Occupant kinetic energy E (eq 20, corrected)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_potential" valueReference="28" description="Occupant potential energy V (eq 21, heave included)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_dissipated" valueReference="29" description="Energy dissipated in the belt dampers since the start" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="neck_moment" valueReference="30" description="Neck moment: the pivot-2 spring moment k_r23 (theta3 - theta2), flexion (head forward) positive" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="neck_axial_force" valueReference="31" description="Axial force of the neck on the head-neck mass at pivot 2, tension positive (gravity included)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="neck_shear_force" valueReference="32" description="Shear force of the neck on the head-neck mass at pivot 2, perpendicular to its axis, forward positive" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="m1" valueReference="33" description="Lower-body mass, legs and pelvis (paper, secondary impact data)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="500" start="26.68"/>
    <Float64 name="m2" valueReference="34" description="Middle-body mass, abdomen, thorax, arms (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="500" start="46.06"/>
    <Float64 name="m3" valueReference="35" description="Upper-body mass, neck and head (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="100" start="5.52"/>
    <Float64 name="k_r12" valueReference="36" description="Rotational stiffness of pivot 1, acts on theta2 - theta (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" min="0" max="1000000" start="280"/>
    <Float64 name="k_r23" valueReference="37" description="Rotational stiffness of pivot 2, acts on theta3 - theta2 (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" min="0" max="1000000" start="200"/>
    <Float64 name="l1" valueReference="38" description="Vehicle CG to lower-body CG (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="3" start="0.3"/>
    <Float64 name="l2" valueReference="39" description="Middle-body length, CG at mid-length (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="2" start="0.427"/>
    <Float64 name="l3" valueReference="40" description="Upper-body length, CG at mid-length (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="2" start="0.24"/>
    <Float64 name="l4" valueReference="41" description="Lever arm of the upper belt on the middle body, eq 22b (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="2" start="0.3"/>
    <Float64 name="l5" valueReference="42" description="Vehicle CG to the upper belt anchor (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="3" start="0.35"/>
    <Float64 name="beta" valueReference="43" description="Angle from the vertical to the line vehicle CG - lower-body CG (project default 60 deg: lower body 0.26 m behind, 0.15 m above the CG)" causality="parameter" variability="fixed" initial="exact" declaredType="rad" min="-3.141592653589793" max="3.141592653589793" start="1.0471975511965976"/>
    <Float64 name="gamma" valueReference="44" description="Angle from the vertical to the line vehicle CG - upper belt anchor (project default 30 deg: anchor 0.30 m above, 0.175 m behind the CG)" causality="parameter" variability="fixed" initial="exact" declaredType="rad" min="-3.141592653589793" max="3.141592653589793" start="0.5235987755982988"/>
    <Float64 name="belt_stiffness_total" valueReference="45" description="Total seat-belt stiffness, lower + upper (paper: 98.1 kN/m)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="100000000" start="98100"/>
    <Float64 name="belt_upper_share" valueReference="46" description="Share of stiffness and damping in the upper belt (paper: upper:lower = 2:3)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.4"/>
    <Float64 name="belt_damping_ratio" valueReference="47" description="Belt damping ratio: c_total = 2 ratio sqrt(k_total (m1+m2+m3)) (paper: 20 %, read as a damping ratio)" causality="parameter" variability="fixed" initial="exact" min="0" max="10" start="0.2"/>
    <Float64 name="slack_lower" valueReference="48" description="Lower belt slack (paper: zero)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="0.5" start="0"/>
    <Float64 name="slack_upper" valueReference="49" description="Upper belt slack (paper: zero)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="0.5" start="0"/>
    <Float64 name="cg_height" valueReference="50" description="Vehicle CG height above the road; only the level of V (paper: 0.452 m)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="5" start="0.452"/>
    <Float64 name="gravity" valueReference="51" description="Gravitational acceleration (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="internal_step" valueReference="52" description="Internal central-difference step; must also satisfy internal_step * omega_max &lt;= 1 (project default 1e-4 s: the study's peaks move by &lt; 0.001 % from 1e-5 s)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-9" max="0.01" start="0.0001"/>
    <Float64 name="der(x)" valueReference="54" description="First time derivative of x over the coming communication step (0: x is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="m/s" start="0" derivative="0"/>
    <Float64 name="der(v)" valueReference="55" description="First time derivative of v over the coming communication step (0: v is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="m/s2" start="0" derivative="1"/>
    <Float64 name="der(z)" valueReference="56" description="First time derivative of z over the coming communication step (0: z is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="m/s" start="0" derivative="2"/>
    <Float64 name="der(z_dot)" valueReference="57" description="First time derivative of z_dot over the coming communication step (0: z_dot is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="m/s2" start="0" derivative="3"/>
    <Float64 name="der(z_ddot)" valueReference="58" description="First time derivative of z_ddot over the coming communication step (0: z_ddot is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="m/s3" start="0" derivative="4"/>
    <Float64 name="der(theta)" valueReference="59" description="First time derivative of theta over the coming communication step (0: theta is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="rad/s" start="0" derivative="5"/>
    <Float64 name="der(theta_dot)" valueReference="60" description="First time derivative of theta_dot over the coming communication step (0: theta_dot is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="rad/s2" start="0" derivative="6"/>
    <Float64 name="der(theta_ddot)" valueReference="61" description="First time derivative of theta_ddot over the coming communication step (0: theta_ddot is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="rad/s3" start="0" derivative="7"/>
    <Float64 name="der(a)" valueReference="62" description="First time derivative of a over the coming communication step (0: a is held); fmi2SetRealInputDerivatives of order 1 in the FMI 2.0 edition" causality="input" variability="continuous" declaredType="m/s3" start="0" derivative="8"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9"/>
    <Output valueReference="10"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="14"/>
    <Output valueReference="15"/>
    <Output valueReference="16"/>
    <Output valueReference="17"/>
    <Output valueReference="18"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="26"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="30"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
  </ModelStructure>
</fmiModelDescription>
