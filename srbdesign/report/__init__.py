"""Output for people: figures (:mod:`.figures`, :mod:`.record_figures`, :mod:`.batch_figures`;
matplotlib is imported only inside their functions) and the Markdown/HTML report
(:mod:`.document`). Below the study layer (the batch runner writes reports), above design."""
