"""The quality check of the IKG (section 3.1.1): uniqueness, validity, consistency and
freedom from conflict of the stored knowledge, plus dangling and orphan nodes."""
