// Stored policies for an equivalent configuration (same config_hash), best first.
// Fused-away policies are skipped: the better performer answers (Eq. 13 fusion).
MATCH (p:Policy)
WHERE p.config_hash = $config_hash
  AND p.fused_into IS NULL
  AND coalesce(p.success_rate, 0.0) >= $min_success_rate
  AND p.sha256 IS NOT NULL
RETURN properties(p) AS policy
ORDER BY p.success_rate DESC, coalesce(p.collision_rate, 1.0) ASC, p.id
LIMIT $limit
