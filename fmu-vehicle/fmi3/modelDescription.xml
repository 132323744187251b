<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="vehicle" instantiationToken="{ce43a31b-fa0c-027b-baf9-5c8baf1914d1}" description="3-DOF vehicle dynamics-crash plant: body x, z, pitch; wheel spin with Coulomb brakes; active suspension; upper and lower plastic front-end rails; rigid barrier" author="crash co-simulation FMUs project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2cs 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="vehicle" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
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
    <Float64 name="time" valueReference="92" description="Simulation time (the independent variable)" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="brake_torque_front" valueReference="0" description="Brake torque at the front axle (magnitude; negative values act as 0)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="brake_torque_rear" valueReference="1" description="Brake torque at the rear axle (magnitude; negative values act as 0)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="suspension_force_front" valueReference="2" description="Active suspension force demand at the front axle, positive up on the body; the plant enforces the actuator stroke limit" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="suspension_force_rear" valueReference="3" description="Active suspension force demand at the rear axle, positive up on the body; the plant enforces the actuator stroke limit" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="x" valueReference="4" description="CG longitudinal position since t = 0 (forward positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v" valueReference="5" description="CG longitudinal velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="a" valueReference="6" description="CG longitudinal acceleration (negative when decelerating)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="z" valueReference="7" description="CG heave from static equilibrium (up positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="z_dot" valueReference="8" description="Heave velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="z_ddot" valueReference="9" description="Heave acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="theta" valueReference="10" description="Pitch angle (nose-down positive)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="theta_dot" valueReference="11" description="Pitch rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="theta_ddot" valueReference="12" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="omega_front" valueReference="13" description="Front axle spin rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="omega_rear" valueReference="14" description="Rear axle spin rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="slip_front" valueReference="15" description="Front tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="slip_rear" valueReference="16" description="Rear tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="tyre_load_front" valueReference="17" description="Front axle tyre load (&gt;= 0; 0 when the wheels are off the road)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="tyre_load_rear" valueReference="18" description="Rear axle tyre load (&gt;= 0)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="brake_force_front" valueReference="19" description="Front tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="brake_force_rear" valueReference="20" description="Rear tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rail_deflection_upper" valueReference="21" description="Upper rail deflection, eq (9a) (0 before contact)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="rail_deflection_lower" valueReference="22" description="Lower rail deflection, eq (9b) corrected (0 before contact)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="rail_force_upper" valueReference="23" description="Upper rail force, pushing the car back" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rail_force_lower" valueReference="24" description="Lower rail force, pushing the car back" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rail_tip_travel_upper" valueReference="25" description="Travel of the upper rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="rail_tip_travel_lower" valueReference="26" description="Travel of the lower rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="crush" valueReference="27" description="CG travel since first contact (0 before)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="suspension_travel_front" valueReference="28" description="Front suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="suspension_travel_rear" valueReference="29" description="Rear suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Boolean name="in_contact" valueReference="30" description="A rail is in contact with the barrier" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="wheel_lifted_front" valueReference="31" description="The front wheels are off the road" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="wheel_lifted_rear" valueReference="32" description="The rear wheels are off the road" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="energy_kinetic" valueReference="33" description="Kinetic energy: body translation and pitch, wheel spin" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_potential" valueReference="34" description="Suspension spring and gravity potential energy, relative to static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_damper" valueReference="35" description="Energy dissipated in the suspension dampers since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_brake" valueReference="36" description="Energy dissipated in the brakes since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_tyre_slip" valueReference="37" description="Energy dissipated by tyre slip since t = 0 (includes energy_tyre_moment)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_tyre_moment" valueReference="38" description="Part of energy_tyre_slip: work of the tyre forces' pitch moment (road-level arm z + h, eq 12)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_rail" valueReference="39" description="Energy absorbed by the rails since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_actuator" valueReference="40" description="Work done by the active suspension on the system since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_initial" valueReference="41" description="Total energy at t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="energy_residual" valueReference="42" description="Balance residual (kinetic + potential + damper + brake + tyre slip + rail - actuator - initial) / initial" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="v0" valueReference="43" description="Initial forward speed; the wheels start rolling without slip (scenario parameter)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100" max="100" start="15"/>
    <Float64 name="barrier_distance" valueReference="44" description="Gap at t = 0 between the rail tips and the barrier; large = barrier far away (scenario parameter)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="1000000" start="1000"/>
    <Float64 name="mass" valueReference="45" description="Body mass m (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="1" max="100000" start="1200"/>
    <Float64 name="pitch_inertia" valueReference="46" description="Pitch moment of inertia I_yy about the CG (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="1" max="1000000" start="1490"/>
    <Float64 name="k_susp_front" valueReference="47" description="Front suspension stiffness k_Sf (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="1" max="100000000" start="36500"/>
    <Float64 name="k_susp_rear" valueReference="48" description="Rear suspension stiffness k_Sr (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="1" max="100000000" start="27500"/>
    <Float64 name="c_susp_front" valueReference="49" description="Front suspension damping c_f (paper); &gt; 0, it also sets how a lifted wheel drops" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.001" max="10000000" start="2200"/>
    <Float64 name="c_susp_rear" valueReference="50" description="Rear suspension damping c_r (paper); &gt; 0" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.001" max="10000000" start="1800"/>
    <Float64 name="l_front" valueReference="51" description="CG to front axle l_f; the rail tips are as far ahead (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="10" start="1.185"/>
    <Float64 name="l_rear" valueReference="52" description="CG to rear axle l_r (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="10" start="1.58"/>
    <Float64 name="cg_height" valueReference="53" description="CG height above the road h (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="5" start="0.452"/>
    <Float64 name="e_upper" valueReference="54" description="Upper rail height above the CG e_1 (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="2" start="0.15"/>
    <Float64 name="e_lower" valueReference="55" description="Lower rail depth below the CG e_2 (project default: a load path below the CG pitches the car nose-down)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="2" start="0.25"/>
    <Int32 name="upper_rail_stages" valueReference="56" description="Upper rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact" min="1" max="6" start="4"/>
    <Float64 name="upper_rail_stiffness_1" valueReference="57" description="Upper rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="2100000"/>
    <Float64 name="upper_rail_stiffness_2" valueReference="58" description="Upper rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="35500"/>
    <Float64 name="upper_rail_stiffness_3" valueReference="59" description="Upper rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="120000"/>
    <Float64 name="upper_rail_stiffness_4" valueReference="60" description="Upper rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="900000"/>
    <Float64 name="upper_rail_stiffness_5" valueReference="61" description="Upper rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="upper_rail_stiffness_6" valueReference="62" description="Upper rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="upper_rail_stage_end_1" valueReference="63" description="Upper rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.04"/>
    <Float64 name="upper_rail_stage_end_2" valueReference="64" description="Upper rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.35"/>
    <Float64 name="upper_rail_stage_end_3" valueReference="65" description="Upper rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.6"/>
    <Float64 name="upper_rail_stage_end_4" valueReference="66" description="Upper rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Float64 name="upper_rail_stage_end_5" valueReference="67" description="Upper rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Int32 name="lower_rail_stages" valueReference="68" description="Lower rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact" min="1" max="6" start="4"/>
    <Float64 name="lower_rail_stiffness_1" valueReference="69" description="Lower rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="3400000"/>
    <Float64 name="lower_rail_stiffness_2" valueReference="70" description="Lower rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="61300"/>
    <Float64 name="lower_rail_stiffness_3" valueReference="71" description="Lower rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="200000"/>
    <Float64 name="lower_rail_stiffness_4" valueReference="72" description="Lower rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="1500000"/>
    <Float64 name="lower_rail_stiffness_5" valueReference="73" description="Lower rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="lower_rail_stiffness_6" valueReference="74" description="Lower rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="lower_rail_stage_end_1" valueReference="75" description="Lower rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.04"/>
    <Float64 name="lower_rail_stage_end_2" valueReference="76" description="Lower rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.35"/>
    <Float64 name="lower_rail_stage_end_3" valueReference="77" description="Lower rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.6"/>
    <Float64 name="lower_rail_stage_end_4" valueReference="78" description="Lower rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Float64 name="lower_rail_stage_end_5" valueReference="79" description="Lower rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Float64 name="rail_restitution" valueReference="80" description="Deflection over which an unloading rail's force falls to 0 before it is deactivated for good (project default; paper: small restitution, plastic)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="1e-6" max="1" start="0.01"/>
    <Float64 name="front_tyre_barrier_travel" valueReference="81" description="CG travel after first contact at which the front wheels reach the barrier; while the travel is at least this the front tyres carry no longitudinal force (project default; paper text)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="1000" start="0.5"/>
    <Float64 name="wheel_radius" valueReference="82" description="Wheel rolling radius r_w (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.05" max="2" start="0.3"/>
    <Float64 name="wheel_inertia_front" valueReference="83" description="Front axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.001" max="1000" start="2"/>
    <Float64 name="wheel_inertia_rear" valueReference="84" description="Rear axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.001" max="1000" start="2"/>
    <Float64 name="mu_peak" valueReference="85" description="Peak friction coefficient mu_0 of eq (3b) (project default; 0 switches the tyre forces off)" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0.9"/>
    <Float64 name="slip_peak" valueReference="86" description="Slip lambda_0 at which mu peaks, eq (3b) (project default, inside the ABS window)" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1" start="0.2"/>
    <Float64 name="slip_velocity_floor" valueReference="87" description="Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="10" start="0.5"/>
    <Float64 name="actuator_stroke" valueReference="88" description="Active suspension stroke from static in the direction of the force (paper text: 100 mm)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="1" start="0.1"/>
    <Float64 name="actuator_fade" valueReference="89" description="Travel over which the active force fades to 0 before the stroke end (project default); &lt;= actuator_stroke" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="1e-6" max="1" start="0.005"/>
    <Float64 name="gravity" valueReference="90" description="Gravitational acceleration (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="internal_step" valueReference="91" description="Internal central-difference step; each fmi2DoStep is sub-stepped, the last sub-step shortened (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-8" max="0.0001" start="1e-5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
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
    <Output valueReference="33"/>
    <Output valueReference="34"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="38"/>
    <Output valueReference="39"/>
    <Output valueReference="40"/>
    <Output valueReference="41"/>
    <Output valueReference="42"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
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
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
  </ModelStructure>
</fmiModelDescription>
