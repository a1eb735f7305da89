# vgyro-cli end to end: real runs on generated data, and the exit code and one-line reason
# for bad input.
set(cli $<TARGET_FILE:vgyro-cli>)
set(work "${CMAKE_CURRENT_BINARY_DIR}")

function(vgyro_cli_test name pattern)
  add_test(NAME cli.${name} COMMAND ${cli} ${ARGN} WORKING_DIRECTORY "${work}")
  set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
endfunction()

function(vgyro_cli_error_test name pattern)
  vgyro_cli_test(${name} "${pattern}" ${ARGN})
  # The command must fail as well as say why: the same run must exit non-zero.
  add_test(NAME cli.${name}.exit_code COMMAND ${cli} ${ARGN} WORKING_DIRECTORY "${work}")
  set_tests_properties(cli.${name}.exit_code PROPERTIES WILL_FAIL TRUE)
endfunction()

file(WRITE "${work}/bad_field.csv" "time_s,g1,g2,g3\n0,1,2,3\n0.01,1,abc,3\n")
file(WRITE "${work}/short_row.csv" "time_s,g1,g2,g3\n0,1,2,3\n0.01,1,2\n")
file(WRITE "${work}/one_gyro.csv" "time_s,g1\n0,1\n0.01,2\n")
file(WRITE "${work}/no_time.csv" "1,2,3\n4,5,6\n7,8,9\n")

vgyro_cli_test(simulate_preset "wrote sim.csv: 6 gyros, 12000 samples at 200 Hz"
               simulate table5-turntable-swing --seed 5 -o sim.csv)
vgyro_cli_test(simulate_custom "wrote custom.csv: 3 gyros, 2000 samples at 100 Hz"
               simulate --gyros 3 --fs 100 --duration 20 --input sine:10,0.5 --arw 2,3,4
               --rrw 50 --corr 0.2 -o custom.csv)
set_tests_properties(cli.simulate_custom PROPERTIES FIXTURES_SETUP custom_csv)
set_tests_properties(cli.simulate_preset PROPERTIES FIXTURES_SETUP sim_csv)
vgyro_cli_test(fuse_table "differencing.*mean of gyros" fuse sim.csv --q 1e3,1e5)
vgyro_cli_test(fuse_custom_reads_header_noise "gyro3" fuse custom.csv --q 1e4 --csv)
vgyro_cli_test(fuse_output "wrote fused rates to fused.csv" fuse sim.csv --q 1e4 -o fused.csv)
# The swing's amplitude is 40 deg * 2 pi * 0.25 Hz = 62.83 deg/s; the fitted column shows it.
vgyro_cli_test(fuse_fitted_sine "sine amplitude \\[deg/s\\].*\ndirect +1e\\+06 +[-0-9.e]+ +62\\.8"
               fuse sim.csv --q 1e6 --reference fitted-sine)
vgyro_cli_test(sweep_markdown "\\| direct +\\| +100 \\|" sweep sim.csv --q 1e2,1e4 --markdown)
vgyro_cli_test(bode_table "differencing" bode --arw 6 --rrw 100 --q 1e3,1e5 -o bode.csv)
set_tests_properties(cli.fuse_table cli.fuse_output cli.sweep_markdown cli.fuse_fitted_sine PROPERTIES
                     FIXTURES_REQUIRED sim_csv)
set_tests_properties(cli.fuse_custom_reads_header_noise PROPERTIES FIXTURES_REQUIRED custom_csv)

vgyro_cli_error_test(bad_field "bad_field.csv:3:3: expected a number, found 'abc'"
                     fuse bad_field.csv --arw 1 --rrw 1)
vgyro_cli_error_test(short_row "short_row.csv:3:.*expected 4 fields" fuse short_row.csv --arw 1 --rrw 1)
vgyro_cli_error_test(one_gyro "at least 2 gyro" fuse one_gyro.csv --arw 1 --rrw 1)
vgyro_cli_error_test(no_time_no_fs "sample rate" fuse no_time.csv --arw 1 --rrw 1)
vgyro_cli_error_test(unknown_column "unknown column 'gyro9'" fuse sim.csv --gyro-cols gyro1_dps,gyro9)
vgyro_cli_error_test(wrong_channel_count "give one value or 6" fuse sim.csv --arw 1,2)
vgyro_cli_error_test(fs_not_positive "fs must be > 0|sample rate" fuse no_time.csv --fs -5 --arw 1 --rrw 1)
vgyro_cli_error_test(q_not_positive "q_omega must be > 0" fuse sim.csv --q 0)
vgyro_cli_error_test(n_below_two "at least 2 gyros" bode --gyros 1 --arw 1 --rrw 1)
vgyro_cli_error_test(no_noise_parameters "no noise parameters" fuse no_time.csv --fs 100)
vgyro_cli_error_test(unknown_option "unknown option --bogus" fuse sim.csv --bogus)
vgyro_cli_error_test(bad_correlation "positive definite" simulate --gyros 4 --corr -0.5 --arw 1 --rrw 1 -o x.csv)
set_tests_properties(cli.unknown_column cli.wrong_channel_count cli.q_not_positive
                     cli.unknown_option cli.unknown_column.exit_code
                     cli.wrong_channel_count.exit_code cli.q_not_positive.exit_code
                     cli.unknown_option.exit_code PROPERTIES FIXTURES_REQUIRED sim_csv)

# MATLAB files: the simulated CSV converted to .mat, then fused from the .mat.
vgyro_cli_test(convert_to_mat "wrote sim.mat: 6 gyros, 12000 samples at 200 Hz" convert sim.csv sim.mat)
set_tests_properties(cli.convert_to_mat PROPERTIES FIXTURES_REQUIRED sim_csv FIXTURES_SETUP sim_mat)
vgyro_cli_test(fuse_mat "differencing.*mean of gyros" fuse sim.mat --arw 6 --rrw 100 --q 1e3)
vgyro_cli_test(convert_mat_to_csv "wrote back.csv: 6 gyros, 12000 samples at 200 Hz" convert sim.mat back.csv)
vgyro_cli_error_test(mat_bad_variable "sim.mat: variable 'gyros' not found \\(variables: vgyro"
                     fuse sim.mat --mat-var gyros --arw 1 --rrw 1)
set_tests_properties(cli.fuse_mat cli.convert_mat_to_csv cli.mat_bad_variable
                     cli.mat_bad_variable.exit_code PROPERTIES FIXTURES_REQUIRED sim_mat)

# allan --fused: a static array whose RRW shows within the record; the noise fitted from
# it feeds both filters, whose output curves join the table and the --curves file.
vgyro_cli_test(simulate_static_array "wrote static3.csv: 3 gyros, 200000 samples at 10 Hz"
               simulate --gyros 3 --fs 10 --duration 20000 --input constant:0 --arw 2
               --rrw 400,800,1200 --seed 4 -o static3.csv)
set_tests_properties(cli.simulate_static_array PROPERTIES FIXTURES_SETUP static3_csv)
vgyro_cli_test(allan_fused "fused outputs: direct at q_omega = 1000 deg/h.*as fitted here.*\ndirect +[0-9.]+ +[0-9.]+.*\ndifferencing +[0-9.]+"
               allan static3.csv --fused --q 1e3 --curves fused_adev.csv)
vgyro_cli_error_test(allan_fused_needs_q "--fused needs --q" allan static3.csv --fused)
set_tests_properties(cli.allan_fused cli.allan_fused_needs_q cli.allan_fused_needs_q.exit_code
                     PROPERTIES FIXTURES_REQUIRED static3_csv)

# The paper's Table 2: from a zero start without initial uncertainty, q_omega = 10 keeps
# only the DC gain sigma_omega^2 / (sigma_omega^2 + sigma_b^2 / N) = 6/7 of 25 deg/s.
vgyro_cli_test(paper_table2_attenuation "\ndirect +10 +21\\.[34]"
               sweep "${PROJECT_SOURCE_DIR}/sample-data/table2-constant.csv" --q 1e8,10
               --init zero --p0-bias 1e-9 --p0-rate 1e-9)

# A user's rate profile: 0 deg/s until 1 s, a ramp to 10 deg/s at 2 s, held after.
file(WRITE "${work}/profile.csv" "# turntable programme\ntime_s,rate_dps\n0,0\n1,0\n2,10\n")
file(WRITE "${work}/bad_profile.csv" "time_s,rate_dps\n0,0\n1,abc\n")
vgyro_cli_test(simulate_profile "wrote profiled.csv: 2 gyros, 300 samples at 100 Hz"
               simulate --gyros 2 --fs 100 --duration 3 --input profile:profile.csv --arw 1
               --rrw 10 -o profiled.csv)
vgyro_cli_error_test(bad_profile "bad_profile.csv:3: rate: expected a number, got 'abc'"
                     simulate --input profile:bad_profile.csv --arw 1 --rrw 1 -o x.csv)
