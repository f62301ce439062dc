# Written by the full mutation check (scripts/mutation_check.py with no budget) when every
# mutant was killed on a committed tree: the bounded check counts changes from `commit`
# and fills its budget with `seconds`.
commit: 2e74ee6dd1833dd33848325a01293bc56244d031
date: '2026-12-18'
mutants: 145
killed: 145
minutes: 28.4
build_s: 7
baseline_s: 401
seconds:
  01_willingness_sign: 4.3
  02_utility_ignores_allocated_tasks: 4.2
  03_utility_is_distance: 4.2
  04_tie_break_larger_name: 4.3
  05_negative_willingness_kept: 4.2
  06_first_waits_for_all: 4.3
  07_first_waits_with_nobody_to_ask: 9.2
  08_refused_assignment_counts_as_success: 4.5
  09_own_reply_ignored: 4.4
  100_unit_willingness_ignores_members: 4.7
  101_partial_failure_keeps_linked: 4.7
  102_pending_needing_ignores_links: 3.1
  103_failure_candidate_by_capability_union: 3.0
  104_remaining_time_without_depot: 5.4
  105_executor_ignores_speed: 6.7
  106_unit_through_completed_tasks: 5.2
  107_unit_inserted_after_a_later_member: 6.2
  108_empty_plan_objective_unreported: 5.0
  109_unrouted_task_placed_on_agent_0: 4.8
  10_planner_called_after_success: 5.8
  110_overlay_planner_section_ignored: 4.0
  111_lone_bound_task_unchecked: 4.9
  112_live_mask_claims_capability_0: 4.9
  113_replan_retry_refused: 12.3
  114_viz_ignores_help_requests: 34.9
  115_gone_planner_waited_out: 9.3
  116_finished_mission_takes_input: 4.8
  117_intruder_holds_a_lock: 4.5
  118_report_with_nan_taken: 4.5
  119_help_request_never_resent: 4.8
  11_interact_state_left_open: 5.0
  120_tick_taken_twice: 4.9
  121_respawned_clock_restarts_at_zero: 32.2
  122_resumed_barrier_awaits_nobody: 2.6
  123_departed_agent_still_awaited: 4.6
  124_respawned_environment_starts_anew: 30.5
  125_journal_skips_task_locks: 4.5
  126_agent_state_not_latched: 36.1
  127_unannounced_tick_forgotten: 3.6
  128_torn_journal_line_replayed: 2.8
  129_unannounced_tick_not_told_again: 32.9
  12_no_idle_during_replan: 5.6
  130_orphaned_replan_forgotten_by_the_replay: 4.4
  131_won_task_append_ignored: 4.8
  132_live_replies_from_snapshot: 5.2
  133_forecast_ignores_append: 4.2
  134_shrink_bound_without_margin: 4.1
  135_sketch_ahead_on_its_bound_taken_as_ahead: 3.1
  136_shrink_bound_ignores_inserted_tasks: 5.3
  137_mutation_threshold_truncated: 45.6
  138_sketched_winner_unwritten: 5.1
  139_copied_winner_not_kept: 3.4
  13_replies_from_start_position: 5.0
  140_slot_freed_a_generation_early: 3.4
  141_sketch_parent_not_kept: 3.1
  142_elite_not_kept: 3.2
  143_shrink_table_kept_for_a_new_chromosome: 3.0
  144_shrink_skips_the_wrong_segment: 3.1
  145_enhanced_routes_not_reoptimised: 4.7
  14_won_task_dropped: 4.2
  15_helpers_never_accept: 10.6
  16_eq5_draw_pinned_low: 3.3
  17_eq5_upper_bound_rounded_out: 3.0
  18_t_rp_local_repair_without_3: 4.7
  19_t_rp_replan_is_request_tick: 4.3
  20_m_d_in_seconds: 4.0
  21_victim_always_first_candidate: 2.9
  22_idle_agent_can_fail: 2.7
  23_failure_during_pending_replan: 4.4
  24_deterministic_tick_not_held: 4.8
  25_task_locks_never_released: 4.5
  26_planner_lock_kept_after_plan: 4.7
  27_planner_repair_credited_to_agents: 4.4
  28_task_lock_not_exclusive: 3.2
  29_lock_table_unsynchronised: 3.0
  30_makespan_without_last_tick: 3.5
  31_executions_count_first_completions: 3.1
  32_barrier_one_short: 3.0
  33_barrier_waits_for_departed: 3.0
  34_clock_rate_cap_ignored: 11.9
  35_ga_swap_ignores_capability: 4.9
  36_ga_insert_ignores_capability: 4.6
  37_ga_initial_ignores_capability: 2.8
  38_ga_swap_no_op: 4.7
  39_ga_no_elitism: 4.8
  40_ga_tournament_picks_worse: 5.0
  41_defaults_key_optional: 5.1
  42_route_time_ignores_duration: 5.5
  43_hung_agent_blocks_everything: 17.2
  44_integer_param_truncates_reals: 5.2
  45_sim_broken_helper_replies: 5.9
  46_failed_agent_releases_every_lock: 3.4
  47_notices_on_the_main_spinner: 15.1
  48_crash_not_detected: 2.7
  49_hang_not_detected: 2.9
  50_dead_agent_still_awaited: 4.4
  51_orphans_only_from_the_dead_agent: 4.1
  52_dead_agent_keeps_task_locks: 4.2
  53_clock_keeps_waiting_for_the_dead: 33.6
  54_leaving_only_in_its_tick: 2.6
  55_restarted_planner_not_noticed: 9.2
  56_respawned_planner_waits_for_a_newer_world: 34.1
  57_replan_never_retried: 5.0
  58_replies_not_deduplicated: 5.3
  59_help_request_not_resent: 34.4
  60_state_not_resent: 4.5
  61_world_state_not_resent: 34.8
  62_non_scalar_key_escapes: 49.2
  63_real_fault_during_pending_replan: 5.0
  64_task_nobody_can_do_not_aborted: 4.3
  65_partial_victim_keeps_lost_tasks: 5.1
  66_partial_takes_an_unshared_capability: 3.1
  67_partial_victim_breaks: 4.2
  68_agents_fall_back_to_the_planner: 4.8
  69_strategy_ignored: 14.7
  70_allocation_round_misses_a_task: 4.5
  71_first_failure_drawn_before_allocation: 4.2
  72_forecast_appends_won_tasks: 4.4
  73_latency_ignores_replan_cost: 4.9
  74_seeded_model_lets_every_reply_through: 5.2
  75_seeded_own_reply_always_seen: 4.7
  76_failure_kind_not_recorded: 2.9
  77_failed_link_never_remade: 22.0
  78_relink_on_first_shortfall: 33.0
  79_failed_agent_not_marked: 3.8
  80_work_starts_with_travel: 3.2
  81_reply_routed_to_responder: 22.3
  82_name_index_trusts_stale_hit: 98.4
  83_machines_file_ignored: 9.4
  84_tick_before_its_world_state: 29.7
  85_negotiators_not_awaited: 11.6
  86_precede_read_backwards: 5.1
  87_depot_not_nearest: 5.1
  88_precedence_cycle_accepted: 4.8
  89_repair_keeps_order: 4.9
  90_group_pin_ignored: 58.9
  91_enhanced_slot_ignores_predecessors: 5.8
  92_two_opt_reverses_linked: 4.5
  93_evaluator_ignores_depots: 4.1
  94_objective_ignores_sum: 4.7
  95_replan_forgets_fixed_predecessor: 4.9
  96_depot_drive_skipped: 6.0
  97_chain_negotiated_task_by_task: 4.8
  98_unit_inserted_out_of_order: 4.0
  99_makespan_ignores_arrival: 2.8
results:
  01_willingness_sign: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesComeFromTheSnapshotOfTheRound, AgentCore.UnwillingWithoutEveryCapabilityOfTheUnit, PartialFailure.TheAgentDropsTheTasksItCanNoLongerDoAndKeepsTheRest,
    ...]'
  02_utility_ignores_allocated_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive, AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute,
    Willingness.UtilityIsOneOverMinimumDistance]'
  03_utility_is_distance: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.TheForecastAppendsAsTheAgentsDo, ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive, AgentCore.RepliesComeFromTheSnapshotOfTheRound,
    ...]'
  04_tie_break_larger_name: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.TieGoesToTheSmallerNameWhateverTheArrivalOrder, Negotiation.TiesGoToTheSmallerNameWhateverTheOrder]'
  05_negative_willingness_kept: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.NobodyWillingFailsAndCallsThePlannerOnce, Negotiator.OneFailedTaskOfSeveralStillCallsThePlannerAfterAllAreNegotiated,
    Negotiator.IncapableNegotiatorIsNoCandidate, ...]'
  06_first_waits_for_all: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.FirstStopsAtTheFirstCheckThatFindsAReply, Negotiation.ReplyPolicies]'
  07_first_waits_with_nobody_to_ask: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.FirstWithNobodyToAskDoesNotWait]'
  08_refused_assignment_counts_as_success: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.WinnerThatRefusesTheAssignmentFailsTheNegotiation]'
  09_own_reply_ignored: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.OwnReplyCompetesAndWinsWithoutAnAssignCall, Negotiator.FirstSeededDecidesOnTheRepliesItsModelLetsThroughTheFirstCheck]'
  100_unit_willingness_ignores_members: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.UnwillingWithoutEveryCapabilityOfTheUnit]'
  101_partial_failure_keeps_linked: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.APartialFailureDropsTheWholeUnit]'
  102_pending_needing_ignores_links: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.LinkedTasksNeedOneAgentForTheWholeUnit]'
  103_failure_candidate_by_capability_union: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.LinkedTasksNeedOneAgentForTheWholeUnit]'
  104_remaining_time_without_depot: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RouteTime.AnAgentAtItsOwnSpeedEndsAtTheNearestDepot]'
  105_executor_ignores_speed: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [RouteExecutor.DrivesAtItsOwnSpeed]'
  106_unit_through_completed_tasks: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Precedence.UnitsFollowThePairsBetweenUncompletedTasks]'
  107_unit_inserted_after_a_later_member: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.AppendKeepsTheOrderOfLinkedTasksOneOfWhichIsInTheRoute, RouteExecutor.InsertsBeforeALaterLinkedTaskAlreadyInTheRoute]'
  108_empty_plan_objective_unreported: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.AnEmptyProblemReportsTheDriveToTheDepots]'
  109_unrouted_task_placed_on_agent_0: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Precedence.ATaskInNoRouteBreaksItsPairsAndItsPin]'
  10_planner_called_after_success: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.SuccessAwardsTheHighestValueAndNeverCallsThePlanner, Negotiator.LockHeldByAnotherAgentSkipsTheTaskWithoutARequest]'
  110_overlay_planner_section_ignored: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GaParams.AnOverlayChangesWhatItsPlannerSectionNames]'
  111_lone_bound_task_unchecked: 'killed: _ctest_glocal_core_gtest_glocal_core_test [PlanningProblem.ALoneTaskBoundToAnAgentThatCannotDoItIsInfeasible]'
  112_live_mask_claims_capability_0: 'killed: _ctest_glocal_core_gtest_glocal_core_test [PlanningProblem.InfeasibleWhenNoLiveAgentHasCapabilityZero]'
  113_replan_retry_refused: 'killed: _ctest_glocal_system_tests_rostest_planner_requests.test'
  114_viz_ignores_help_requests: 'killed: _ctest_glocal_system_tests_rostest_viz_negotiation.test'
  115_gone_planner_waited_out: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [PlanWatch.APlannerSeenGoneEndsTheWaitAtTheFirstProbe]'
  116_finished_mission_takes_input: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.TheEndComesOnceAndNoInputIsTakenAfterIt, EnvironmentSession.AShutdownKeepsWhatWasDoneAndSaysWhichTickItInterrupted,
    EnvironmentSession.ANoticeGoesInOrderAndOnlyThoseItMayHaveReachedAreAwaited, ...]'
  117_intruder_holds_a_lock: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSessionBoundary.ALockInAnUnknownOrDeadNameOrForAnUnknownTaskIsRefusedAndChangesNothing]'
  118_report_with_nan_taken: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSessionBoundary.AStateWithABadNumberCodeOrTaskIsRefused]'
  119_help_request_never_resent: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [NegotiatorConfigOf.EveryFieldComesFromTheRunAndTheAgent]'
  11_interact_state_left_open: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.StoppedNegotiatorStillLeavesTheInteractState]'
  120_tick_taken_twice: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentSession.ATickSentAgainIsTakenOnce]'
  121_respawned_clock_restarts_at_zero: 'killed: glocal_fault_clock_crash_mid_route'
  122_resumed_barrier_awaits_nobody: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.ARespawnedClockResumesAtTheClosedTickAndWaitsOnlyForWhomItAwaited]'
  123_departed_agent_still_awaited: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.TheBarrierStateIsTheLastAnnouncedTickLessWhoLeftSince]'
  124_respawned_environment_starts_anew: 'killed: glocal_fault_environment_crash_mid_route'
  125_journal_skips_task_locks: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [SessionJournal.ARespawnAtAnyPointGoesOnExactlyAsTheUndisturbedRun]'
  126_agent_state_not_latched: 'killed: glocal_fault_environment_crash_mid_route'
  127_unannounced_tick_forgotten: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [SessionJournal.AReplayTellsWhatWasLeftUndoneAndTheEnd]'
  128_torn_journal_line_replayed: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [JournalFile.AFileIsThisRunsOrStartedAnewAndAnUnfinishedLastLineIsDropped]'
  129_unannounced_tick_not_told_again: 'killed: glocal_fault_environment_crash_during_notices'
  12_no_idle_during_replan: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.IdlesWhileReplanPendingAndWaitsForTheDeterministicPlan, AgentCore.RealTimeReplanIdlesUntilThePlanArrivesThenAdoptsIt]'
  130_orphaned_replan_forgotten_by_the_replay: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [SessionJournal.AReplanWhoseRequesterDiedIsStillToFollowUpAfterTheReplay]'
  131_won_task_append_ignored: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.AppendPutsTheWonTaskLast]'
  132_live_replies_from_snapshot: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive]'
  133_forecast_ignores_append: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.TheForecastAppendsAsTheAgentsDo]'
  134_shrink_bound_without_margin: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [ShrinkBound.HoldsWhereDetoursVanish]'
  135_sketch_ahead_on_its_bound_taken_as_ahead: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  136_shrink_bound_ignores_inserted_tasks: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [ShrinkBound.HandComputedTwoAgentsOnALine, ShrinkBound.NeverAboveTheChildAndTheSketchIsThePlainShrinksChild]'
  137_mutation_threshold_truncated: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Rng.Below53IsChance]'
  138_sketched_winner_unwritten: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  139_copied_winner_not_kept: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  13_replies_from_start_position: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute]'
  140_slot_freed_a_generation_early: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.FeasibleAndNeverWorseThanBestInitial]'
  141_sketch_parent_not_kept: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  142_elite_not_kept: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.ElitismNeverLosesTheBestPlan]'
  143_shrink_table_kept_for_a_new_chromosome: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  144_shrink_skips_the_wrong_segment: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.AgentGrowKeepsFeasibility, Mutations.AgentShrinkKeepsFeasibility, Mutations.MixedKeepsFeasibility,
    ...]'
  145_enhanced_routes_not_reoptimised: 'killed: glocal_planner_enhanced_quality'
  14_won_task_dropped: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.CheapestGoesWhereTheRouteGrowsLeast, WonTaskInsertion.TheForecastAppendsAsTheAgentsDo, ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive,
    ...]'
  15_helpers_never_accept: 'killed: _ctest_glocal_system_tests_rostest_mission_failures__approach_glocal__failures_1.test'
  16_eq5_draw_pinned_low: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [FailureInjector.DrawsSpreadOverTheWholeWindow, FailureInjector.WindowBoundsRoundInward]'
  17_eq5_upper_bound_rounded_out: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [FailureInjector.WindowBoundsRoundInward]'
  18_t_rp_local_repair_without_3: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterALocalRepairTheNextFailureCountsFromFailurePlusLocalRepairTicks, RefereeFaults.RealFaultGoesFirstAndAnInjectedFailureDueThenFollowsAtTheNextTick]'
  19_t_rp_replan_is_request_tick: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival, Referee.FailureDueDuringAPendingReplanWaitsForThePlan]'
  20_m_d_in_seconds: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.MissionDurationIsConvertedFromSecondsToTicks]'
  21_victim_always_first_candidate: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [FailureInjector.VictimIsAnyCandidate, Referee.VictimIsDrawnAmongAllCandidates]'
  22_idle_agent_can_fail: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.ANoticeGoesInOrderAndOnlyThoseItMayHaveReachedAreAwaited, EnvironmentSession.AnInjectedVictimIsToldFirstThenEverySurvivor,
    Referee.FirstFailureTickIsEquationFiveFromTickZero, ...]'
  23_failure_during_pending_replan: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.FailureDueDuringAPendingReplanWaitsForThePlan]'
  24_deterministic_tick_not_held: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival, RefereeFaults.PlannerLockGivenUpBeforeThePlanEndsTheMission]'
  25_task_locks_never_released: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.TaskLocksLastOneTickAndAreExclusive]'
  26_planner_lock_kept_after_plan: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival]'
  27_planner_repair_credited_to_agents: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival, SessionJournal.ARespawnAtAnyPointGoesOnExactlyAsTheUndisturbedRun]'
  28_task_lock_not_exclusive: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LockTable.OneNegotiatorPerTask, LockTable.ExactlyOneWinnerAmongConcurrentContenders, Referee.TaskLocksLastOneTickAndAreExclusive,
    ...]'
  29_lock_table_unsynchronised: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test'
  30_makespan_without_last_tick: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.MissionEndsAtTheLastCompletionWithoutAnotherFailure, WorldBook.FirstCompletionAndRepeatedExecutions,
    WorldBook.MakespanBeforeAndAtTheFirstCompletion, ...]'
  31_executions_count_first_completions: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.FirstCompletionAndRepeatedExecutions, MissionResult.YamlHasTheDesignFields]'
  32_barrier_one_short: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.DoesNotAdvanceWhileANotifiedAgentIsNegotiating, TickBarrier.AnAgentMayReportBeforeTheLeaderNamesIt, TickBarrier.LeavingParticipantIsNoLongerAwaited,
    ...]'
  33_barrier_waits_for_departed: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.LeavingParticipantIsNoLongerAwaited, TickBarrier.DeadParticipantReportedGoneInAnyTick]'
  34_clock_rate_cap_ignored: 'killed: _ctest_glocal_system_tests_rostest_clock_rate.test'
  35_ga_swap_ignores_capability: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.TaskSwapKeepsFeasibility, Mutations.MixedKeepsFeasibility, Mutations.ShrinkRefusesWhenOnlyTheVictimIsCapable,
    ...]'
  36_ga_insert_ignores_capability: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.TaskInsertKeepsFeasibility, Mutations.MixedKeepsFeasibility, GeneticPlanner.FeasibleAndNeverWorseThanBestInitial,
    ...]'
  37_ga_initial_ignores_capability: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.TaskSwapKeepsFeasibility, Mutations.TaskInsertKeepsFeasibility, Mutations.AgentGrowKeepsFeasibility,
    ...]'
  38_ga_swap_no_op: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [ReferenceMutations.GeneticPlannerGivesTheSeedImplementationsMakespans]'
  39_ga_no_elitism: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.ElitismNeverLosesTheBestPlan, ReferenceMutations.GeneticPlannerGivesTheSeedImplementationsMakespans]'
  40_ga_tournament_picks_worse: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BeatsRandomFeasiblePlans, GeneticPlanner.SketchedChildrenGiveThePlainGAsPlans, ReferenceMutations.GeneticPlannerGivesTheSeedImplementationsMakespans]'
  41_defaults_key_optional: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RunConfig.EveryKeyOfEveryDefaultsFileIsRequired]'
  42_route_time_ignores_duration: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Routes.OpenTourHandComputed, Routes.ClosedTourAddsWayHome, PlanIo.RoundTripAndMakespan]'
  43_hung_agent_blocks_everything: 'killed: glocal_environment_watchdog'
  44_integer_param_truncates_reals: 'killed: _ctest_glocal_ros_rostest_test_params.test'
  45_sim_broken_helper_replies: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentSession.TheVictimNegotiatesNothingAndLeavesWithItsWorldState]'
  46_failed_agent_releases_every_lock: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LockTable.FailedAgentReleasesItsTaskLocksOnly]'
  47_notices_on_the_main_spinner: 'killed: glocal_environment_watchdog'
  48_crash_not_detected: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LivenessMonitor.ADroppedLinkIsACrashAndSilenceIsAHang, LivenessMonitor.ALinkDownOnceAndBackUpIsNoCrash]'
  49_hang_not_detected: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LivenessMonitor.ADroppedLinkIsACrashAndSilenceIsAHang]'
  50_dead_agent_still_awaited: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.TheBarrierStateIsTheLastAnnouncedTickLessWhoLeftSince, EnvironmentSession.ADeadAgentIsAskedNothing,
    EnvironmentSession.AgentsGoneBeforeTheStartAreListedInOrder, ...]'
  51_orphans_only_from_the_dead_agent: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.ADeadAgentIsAskedNothing, RefereeFaults.CrashedAgentIsNoLongerAwaitedAndItsTasksAreAnnouncedAtTheNextClosedTick,
    RefereeFaults.CompletedTasksAreNotRepairedAndADeadAgentsStateOfTheTickIsDropped, ...]'
  52_dead_agent_keeps_task_locks: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeFaults.CrashedAgentIsNoLongerAwaitedAndItsTasksAreAnnouncedAtTheNextClosedTick]'
  53_clock_keeps_waiting_for_the_dead: 'killed: glocal_fault_negotiator_crash_mid_negotiation'
  54_leaving_only_in_its_tick: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.DeadParticipantReportedGoneInAnyTick]'
  55_restarted_planner_not_noticed: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [PlanWatch.APlannerThatStartsAgainAfterTheRequestKnowsNothingOfIt]'
  56_respawned_planner_waits_for_a_newer_world: 'killed: glocal_fault_planner_crash_during_replan'
  57_replan_never_retried: 'killed: _ctest_glocal_core_gtest_glocal_core_test [ReplanRetry.FailedFirstRequestIsRetriedWithoutWaiting, ReplanRetry.PlannerLostAfterAcceptingIsAskedAgain, ReplanRetry.GivesUpAfterTheLastRetry,
    ...]'
  58_replies_not_deduplicated: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.ASecondReplyOfTheSameResponderReplacesItsFirst]'
  59_help_request_not_resent: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.LostRequestIsSentAgainUntilTheRepliesAreIn]'
  60_state_not_resent: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentSession.AStateGoesAgainUntilItsWorldStateComes]'
  61_world_state_not_resent: 'killed: glocal_fault_message_loss_5_percent_glocal'
  62_non_scalar_key_escapes: 'killed: glocal_fuzz_readers'
  63_real_fault_during_pending_replan: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeFaults.RealFaultDuringAPendingReplanWaitsForThePlanAndOneTickMore]'
  64_task_nobody_can_do_not_aborted: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeFaults.ATaskNoSurvivorCanDoEndsTheMissionWithTheReason]'
  65_partial_victim_keeps_lost_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.APartialFailureDropsTheWholeUnit, PartialFailure.TheAgentDropsTheTasksItCanNoLongerDoAndKeepsTheRest,
    PartialFailure.AnAgentNeverToldOfItsLossLearnsItFromTheWorldState]'
  66_partial_takes_an_unshared_capability: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereePartial.APartialFailureTakesTheOnlyCapabilityAnotherLiveAgentAlsoHas, RefereePartial.TheOutcomeNamesTheLostCapabilityAndTheTasksThatNeedIt,
    RefereePartial.PartialWaitsWhileNoCapabilityCanGoAndMixedFallsBackToAFullFailure, ...]'
  67_partial_victim_breaks: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereePartial.APartialFailureTakesTheOnlyCapabilityAnotherLiveAgentAlsoHas]'
  68_agents_fall_back_to_the_planner: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.WithoutPlannerFallbackAFailedNegotiationLeavesTheTaskUnplaced]'
  69_strategy_ignored: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.AStrategyThatSaysPlannerSkipsTheNegotiationAndCallsThePlannerAtOnce]'
  70_allocation_round_misses_a_task: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeAgents.TickZeroIsAnAllocationRoundOverEveryTaskAndNoFailureIsDrawnBeforeItIsInPlace]'
  71_first_failure_drawn_before_allocation: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeAgents.TickZeroIsAnAllocationRoundOverEveryTaskAndNoFailureIsDrawnBeforeItIsInPlace]'
  72_forecast_appends_won_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.TheForecastAppendsAsTheAgentsDo, RepairForecast.FullFailureRoundWinnersRoutesAndEstimates]'
  73_latency_ignores_replan_cost: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [RepairStrategy.EachRuleAtItsThreshold, RepairStrategy.TheRunsStrategyFromItsParameters]'
  74_seeded_model_lets_every_reply_through: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.FirstSeededDecidesOnTheRepliesItsModelLetsThroughTheFirstCheck, SeededReplies.TheFirstCheckFindsWhatHadArrivedAndNothingDependsOnArrivalOrder,
    SeededReplies.DelaysAreUniformOverTheirRange]'
  75_seeded_own_reply_always_seen: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.FirstSeededDecidesOnTheRepliesItsModelLetsThroughTheFirstCheck]'
  76_failure_kind_not_recorded: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [MissionResult.YamlHasTheDesignFields]'
  77_failed_link_never_remade: 'killed: _ctest_glocal_system_tests_rostest_relink.test'
  78_relink_on_first_shortfall: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RelinkRule.ShortInTwoChecksInARowIsRemade, RelinkRule.ShortOnceThenWholeIsNotRemade, RelinkRule.StartsOverAfterRemaking]'
  79_failed_agent_not_marked: 'killed: _ctest_glocal_viz_gtest_glocal_viz_test [MissionView.WorldStateShowsRoutesDoneTasksFailuresAndThePlanner]'
  80_work_starts_with_travel: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.EachCompletionKnowsWhenItsTravelAndItsWorkStarted]'
  81_reply_routed_to_responder: 'killed: _ctest_glocal_system_tests_rostest_local_repair.test'
  82_name_index_trusts_stale_hit: 'killed: _ctest_glocal_core_gtest_glocal_core_test [NameIndex.FollowsEditsMadeAfterALookUp]'
  83_machines_file_ignored: 'killed: glocal_multi_machine'
  84_tick_before_its_world_state: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [TickRunnable.ATickWaitsForTheWorldStateOfTheTickBefore, AgentSession.ATickAheadOfItsWorldStateRunsWhenThatWorldStateComes]'
  85_negotiators_not_awaited: 'killed: _ctest_glocal_system_tests_rostest_local_repair.test'
  86_precede_read_backwards: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Ectsp.ReadsTheTablesAsAMission, Ectsp.ObjectiveMatchesAHandComputation, Ectsp.InstanceZeroOptimumByExhaustiveSearch]'
  87_depot_not_nearest: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RouteTime.AnAgentAtItsOwnSpeedEndsAtTheNearestDepot, Ectsp.ObjectiveMatchesAHandComputation]'
  88_precedence_cycle_accepted: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Ectsp.MalformedTablesNameFileAndLine, MissionExtensions.BadPrecedenceAndWeightsAreRejected]'
  89_repair_keeps_order: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, PrecedenceRepair.SwapsAPairThatIsOutOfOrderInItsSlots, PrecedenceRepair.LeavesGenesThatKeepEveryPairAlone,
    ...]'
  90_group_pin_ignored: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, EnhancedSearch.EveryMoveKeepsPrecedencePinsAndCapabilities]'
  91_enhanced_slot_ignores_predecessors: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, EnhancedSearch.EveryMoveKeepsPrecedencePinsAndCapabilities]'
  92_two_opt_reverses_linked: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, EnhancedSearch.EveryMoveKeepsPrecedencePinsAndCapabilities]'
  93_evaluator_ignores_depots: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Evaluator.EqualsCoreMakespan, Evaluator.ObjectiveWithDepotsWeightsAndSpeedsMatchesTheReference, GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective,
    ...]'
  94_objective_ignores_sum: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Evaluator.HandWorkedObjective, GeneticPlanner.AnEmptyProblemReportsTheDriveToTheDepots]'
  95_replan_forgets_fixed_predecessor: 'killed: _ctest_glocal_core_gtest_glocal_core_test [PlanningProblem.ASuccessorOfATaskInProgressIsBoundToItsAgent, PlanningProblem.AGroupNoLiveAgentCanDoIsInfeasible,
    PlanningProblem.ALoneTaskBoundToAnAgentThatCannotDoItIsInfeasible]'
  96_depot_drive_skipped: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.DrivesToItsDepotAfterItsLastTaskButNotDuringAReplan]'
  97_chain_negotiated_task_by_task: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.NegotiatesAChainAsOneUnitAndInsertsItWhole, AgentCore.UnwillingWithoutEveryCapabilityOfTheUnit, AgentCore.APartialFailureDropsTheWholeUnit]'
  98_unit_inserted_out_of_order: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.NegotiatesAChainAsOneUnitAndInsertsItWhole]'
  99_makespan_ignores_arrival: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.WithDepotsTheMissionEndsWhenEveryLiveAgentIsThere]'
