"""libcosim side of the cross-checks (libcosimpy, the Python binding of the Open Simulation
Platform's master; pinned in requirements.txt). The Rust integration tests run this script with
the .venv Python and compare what it writes with fmpy and the bundled master.

Commands (print one line of JSON as the last line on stdout, or exit non-zero with a message;
libcosim's own log lines, level warning and above, come before it on stdout):
  variables FMU
      loads FMU as a local slave; lists the variables libcosim kept (name, value reference,
      type, causality, variability). What libcosim printed while loading (e.g. "FMI 2.0
      Enumeration variable type not supported, variable with name road.source will be
      ignored") comes before the JSON line, which the caller inspects.
  simulate FMU OUT.csv --stop S --step H [--start NAME=VALUE ...] [--change T:NAME=VALUE ...]
                       [--record NAME,NAME]
      sets every --start value as an initial value (Real, Integer or Boolean by the variable's
      type, Integer for an integer switch), steps with the fixed step H to S and at the first
      communication point >= T sets NAME=VALUE with an override manipulator; writes the
      recorded Real variables after every step (time is the step's end), full precision.
  ssp SSP OUT.csv --stop S [--step H] --record Component.variable,...
      CosimExecution.from_ssp_file(SSP, step_size=H) (without --step: the SSD's own step, the
      osp:FixedStepAlgorithm annotation); libcosim applies the SSD's parameter bindings and
      connections; steps to S and writes the recorded variables (Real, Integer as numbers)
      after every step; the JSON line gives the steps and the wall time of the stepping [s].
"""

import json
import sys

import run_options


def load(fmu, step):
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    log_output_level(CosimLogLevel.WARNING)
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave
    execution = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    slave = CosimLocalSlave(fmu_path=fmu, instance_name='m')
    index = execution.add_local_slave(local_slave=slave)
    if index < 0:
        sys.exit('libcosim could not load %s' % fmu)
    variables = {v.name.decode(): v for v in execution.slave_variables(index)}
    return execution, slave, index, variables


def main(argv):
    cmd = argv[1]
    if cmd == 'variables':
        _, _, index, variables = load(argv[2], 1e-3)
        print(json.dumps([{'name': n, 'vr': v.reference, 'type': v.type, 'causality': v.causality,
                           'variability': v.variability} for n, v in variables.items()]))
        return
    if cmd == 'ssp':
        return ssp(argv[2:])
    if cmd != 'simulate':
        sys.exit('unknown command %s' % cmd)
    fmu, out = argv[2], argv[3]
    o = run_options.with_starts_and_changes(run_options.parser('cosim_tool.py simulate', record=[])).parse_args(argv[4:])
    stop, step, starts, changes, record = o.stop, o.step, o.start, o.change, o.record
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    execution, slave, index, variables = load(fmu, step)

    def var(name):
        if name not in variables:
            sys.exit('libcosim does not know the variable %s (ignored on load?)' % name)
        return variables[name]

    for name, value in starts:
        v = var(name)
        ok = {0: lambda: execution.real_initial_value(index, v.reference, float(value)),
              1: lambda: execution.integer_initial_value(index, v.reference, int(value)),
              3: lambda: execution.boolean_initial_value(index, v.reference, value in ('1', 'true'))}[v.type]()
        if not ok:
            sys.exit('libcosim refused the initial value %s=%s' % (name, value))
    manipulator = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=manipulator)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    vrs = [var(n).reference for n in record]
    n = int(round(stop / step))
    rows = []
    pending = sorted(changes)
    for k in range(n):
        t = k * step
        while pending and pending[0][0] <= t + 1e-12:
            _, (name, value) = pending.pop(0)
            v = var(name)
            if v.type == 0:
                ok = manipulator.slave_real_values(index, [v.reference], [float(value)])
            elif v.type == 1:
                ok = manipulator.slave_integer_values(index, [v.reference], [int(value)])
            else:
                sys.exit('%s: only Real and Integer changes are supported here' % name)
            if not ok:
                sys.exit('libcosim refused %s=%s at t = %s s' % (name, value, t))
        if not execution.step():
            sys.exit('libcosim: the step at t = %s s failed' % t)
        rows.append([(k + 1) * step] + list(observer.last_real_values(index, vrs)))
    with open(out, 'w') as f:
        f.write(','.join(['time'] + record) + '\n')
        f.write('\n'.join(','.join(repr(float(x)) for x in r) for r in rows))
    print(json.dumps({'steps': n, 'ignored': []}))


def ssp(args):
    import time
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    log_output_level(CosimLogLevel.WARNING)
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    path, out = args[0], args[1]
    o = run_options.parser('cosim_tool.py ssp', record=[]).parse_args(args[2:])
    stop, step, record = o.stop, o.step, o.record
    execution = CosimExecution.from_ssp_file(ssp_path=path, step_size=None if step is None else int(round(step * 1e9)))
    if step is None:
        sys.exit('give --step: the libcosimpy binding does not report the SSD step')
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    cols = []  # (slave index, reference, type) per recorded name
    for name in record:
        comp, var = name.split('.', 1)
        index = execution.slave_index_from_instance_name(comp)
        if index is None or index < 0:
            sys.exit('libcosim has no component %s' % comp)
        vs = {v.name.decode(): v for v in execution.slave_variables(index)}
        if var not in vs:
            sys.exit('libcosim does not know %s (ignored on load?)' % name)
        cols.append((index, vs[var].reference, vs[var].type))
    n = int(round(stop / step))
    rows = []
    t0 = time.perf_counter()
    for k in range(n):
        if not execution.step():
            sys.exit('libcosim: the step at t = %s s failed' % (k * step))
        row = [(k + 1) * int(round(step * 1e9)) / 1e9]
        for index, ref, ty in cols:
            if ty == 0:
                row.append(observer.last_real_values(index, [ref])[0])
            elif ty == 1:
                row.append(float(observer.last_integer_values(index, [ref])[0]))
            else:
                row.append(float(observer.last_boolean_values(index, [ref])[0]))
        rows.append(row)
    wall = time.perf_counter() - t0
    with open(out, 'w') as f:
        f.write(','.join(['time'] + record) + '\n')
        f.write('\n'.join(','.join(repr(float(x)) for x in r) for r in rows))
    print(json.dumps({'steps': n, 'wall_s': wall}))


if __name__ == '__main__':
    main(sys.argv)
