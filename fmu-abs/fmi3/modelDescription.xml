<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="abs" instantiationToken="{29901ce1-07ca-102c-62dd-3b20a40cba70}" description="Vehicle dynamics controller: ABS slip relay per axle, active suspension, anti-pitch and under-pitch (sampled)" author="crash co-simulation FMUs project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2cs 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="abs" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" fixedInternalStepSize="0.001" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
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
    <Float64 name="time" valueReference="23" description="Simulation time (the independent variable)" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="v" valueReference="0" description="Vehicle speed (forward positive)" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="omega_front" valueReference="1" description="Front axle spin rate" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="omega_rear" valueReference="2" description="Rear axle spin rate" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="theta" valueReference="3" description="Body pitch angle, nose-down positive" causality="input" variability="continuous" declaredType="rad" start="0"/>
    <Float64 name="theta_dot" valueReference="4" description="Body pitch rate, nose-down positive" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="brake_torque_front" valueReference="5" description="Brake torque demanded at the front axle (&gt;= 0)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="brake_torque_rear" valueReference="6" description="Brake torque demanded at the rear axle (&gt;= 0)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="suspension_force_front" valueReference="7" description="Active suspension force demanded at the front axle, positive up on the body" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Float64 name="suspension_force_rear" valueReference="8" description="Active suspension force demanded at the rear axle, positive up on the body" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Boolean name="brake_applied_front" valueReference="9" description="ABS relay state of the front axle (true = brake applied)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="brake_applied_rear" valueReference="10" description="ABS relay state of the rear axle (true = brake applied)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="slip_estimate_front" valueReference="11" description="Front slip the controller computed at the latest sample" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="slip_estimate_rear" valueReference="12" description="Rear slip the controller computed at the latest sample" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="case" valueReference="13" description="Study case of Table 1: 1 free rolling, 2 ABS, 3 ABS + AS, 4 ABS + anti-pitch, 5 ABS + under-pitch (paper, Table 1)" causality="parameter" variability="fixed" initial="exact" min="1" max="5" start="2"/>
    <Float64 name="slip_release" valueReference="14" description="Slip at which the ABS releases the brake (paper text: 0.3)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.3"/>
    <Float64 name="slip_apply" valueReference="15" description="Slip at which the ABS re-applies the brake (paper text: 0.18); must be below slip_release" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.18"/>
    <Float64 name="brake_torque_max_front" valueReference="16" description="Front axle brake torque when applied (project default: enough to lock the wheels, so the ABS cycles)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m" min="0" max="100000" start="3000"/>
    <Float64 name="brake_torque_max_rear" valueReference="17" description="Rear axle brake torque when applied (project default: enough to lock the wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m" min="0" max="100000" start="1500"/>
    <Float64 name="wheel_radius" valueReference="18" description="Wheel rolling radius used for the slip (project default; must match the vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.05" max="2" start="0.3"/>
    <Float64 name="slip_velocity_floor" valueReference="19" description="Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default, keeps the slip finite at standstill)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="10" start="0.5"/>
    <Float64 name="suspension_force" valueReference="20" description="Active suspension force per axle (paper text: 2000 N per wheel)" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0" max="100000" start="2000"/>
    <Float64 name="anti_pitch_band" valueReference="21" description="Anti-pitch (case 4): u_front = -u_rear = suspension_force * clip(theta / anti_pitch_band, -1, 1) (project default 0.25 deg)" causality="parameter" variability="fixed" initial="exact" declaredType="rad" min="1e-6" max="1" start="0.004363323129985824"/>
    <Float64 name="sample_period" valueReference="22" description="Controller sample period; outputs change only at sample instants (project default: the default communication step)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-7" max="10" start="0.001"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
    <Output valueReference="9"/>
    <Output valueReference="10"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
  </ModelStructure>
</fmiModelDescription>
