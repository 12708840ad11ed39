"""Task decomposition and configuration searching: the paper's Algorithm 1 (section 3.1.2).

One module per named step, each a plain function:

- :func:`services.decomposition.divide.divide_component` (Divide_component)
- :func:`services.decomposition.rule_search.task_search_rule` (Task_search_rule)
- :func:`services.decomposition.semantic.task_search_semantic` (Task_search_semantic, Eq. 2)
- :func:`services.decomposition.semantic.find_maxprob_task` (Find_maxprob_task, Eq. 3)
- :func:`services.decomposition.configuration.find_configuration` (Find_configuration)
- :func:`services.decomposition.conflict.conflict` (Conflict, Eq. 4)
- :func:`services.decomposition.fusion.fusion` (Fusion, Eq. 5 and 6)

:mod:`services.decomposition.service` runs them in the order of Algorithm 1 behind
``POST /v1/decompose`` and ``POST /v1/configure``; :mod:`services.decomposition.marl_spec`
is the contract with the trainer (``MarlSpec``, ``build_env_config``, ``build_train_config``,
``config_hash``); :mod:`services.decomposition.reuse` decides whether a stored Policy can be
reused (``choose_policy`` returns a ``ReuseDecision``: ``policy`` is None when training is
needed, ``rejected`` says why each other policy does not answer). A Policy written back
with ``config_hash = config_hash(spec)`` and an evaluation above both reuse thresholds is
found again by the next identical task.
"""
